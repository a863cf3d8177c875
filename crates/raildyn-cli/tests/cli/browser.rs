//! The report as a reader sees it (issue 15 item 8): `index.html` opened in headless Chromium
//! (Debian's package, which `.ci/run` installs when missing and then runs this test), with no
//! console message, no broken link or anchor, every figure rendered at a real size, nothing
//! wider than a 420 px phone, and a screenshot kept as `target/report-screenshot.png`.
//!
//! Ignored by default (it needs the browser): `cargo test --release -p raildyn-cli --test cli
//! -- --ignored report_in_a_browser`.

use super::*;

/// The checks, run by a page that holds the report in a frame of the given width.
const HARNESS: &str = r#"<!DOCTYPE html><html><body style="margin:0">
<iframe id="f" src="index.html" style="width:WIDTHpx;height:3000px;border:0"></iframe>
<script>
window.addEventListener('load', () => {
  const w = document.getElementById('f').contentWindow, d = w.document, out = [];
  d.querySelectorAll('svg').forEach((s, i) => {
    const r = s.getBoundingClientRect();
    if (!(r.width >= 200 && r.height >= 100)) out.push('figure ' + i + ' renders at ' + r.width + 'x' + r.height);
  });
  d.querySelectorAll('a[href]').forEach(a => {
    const h = a.getAttribute('href');
    if (h.startsWith('#')) { if (!d.getElementById(h.slice(1))) out.push('no section ' + h); return; }
    const x = new XMLHttpRequest();
    x.open('GET', h, false);
    try { x.send(); if (x.status !== 200 && x.status !== 0) out.push('link ' + h + ': ' + x.status); }
    catch (e) { out.push('broken link ' + h); }
  });
  if (d.documentElement.scrollWidth > WIDTH + 1) out.push('the page is ' + d.documentElement.scrollWidth + ' px wide in a WIDTH px window');
  document.body.setAttribute('data-result', out.length ? out.join(' | ') : 'OK');
});
</script></body></html>"#;

fn chromium() -> Command {
    let mut c = Command::new("chromium");
    c.args([
        "--headless",
        "--no-sandbox",
        "--disable-gpu",
        "--disable-quic",
        "--no-first-run",
        "--disable-background-networking",
        "--disable-component-update",
        "--disable-sync",
        "--allow-file-access-from-files",
        "--enable-logging=stderr",
        "--v=0",
        "--virtual-time-budget=10000",
    ]);
    c
}

#[test]
#[ignore = "needs Chromium: .ci/run installs it and runs this test"]
fn report_in_a_browser() {
    let dir = temp_dir("browser");
    let o = raildyn(&["report", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", stderr(&o));
    for width in [1280, 420] {
        let harness = dir.join(format!("harness-{width}.html"));
        std::fs::write(&harness, HARNESS.replace("WIDTH", &width.to_string())).unwrap();
        let profile = dir.join(format!("profile-{width}"));
        let out = chromium()
            .arg(format!("--user-data-dir={}", profile.display()))
            .arg("--dump-dom")
            .arg(format!("file://{}", harness.display()))
            .output()
            .expect("chromium runs (apt-get install chromium)");
        let dom = String::from_utf8_lossy(&out.stdout);
        let log = String::from_utf8_lossy(&out.stderr);
        let result = dom
            .split("data-result=\"")
            .nth(1)
            .and_then(|r| r.split('"').next())
            .unwrap_or("the harness did not run");
        assert_eq!(result, "OK", "at {width} px: {result}");
        // The report has no script: any console message from it is an error or a warning.
        let console: Vec<&str> = log
            .lines()
            .filter(|l| l.contains(":CONSOLE") && l.contains("index.html"))
            .collect();
        assert!(console.is_empty(), "console at {width} px: {console:#?}");
    }
    // A screenshot for the CI artifacts.
    let shot =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../target/report-screenshot.png");
    let out = chromium()
        .arg(format!(
            "--user-data-dir={}",
            dir.join("profile-shot").display()
        ))
        .arg(format!("--screenshot={}", shot.display()))
        .arg("--window-size=1280,2400")
        .arg(format!("file://{}", dir.join("index.html").display()))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        std::fs::metadata(&shot)
            .map(|m| m.len() > 10_000)
            .unwrap_or(false),
        "screenshot"
    );
}
