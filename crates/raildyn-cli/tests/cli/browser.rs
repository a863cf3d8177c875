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
  // Figures an engineer reads (issue 40 item 13): the legend box (the rect drawn with the
  // legend's border colour; what follows it is the legend's own samples and text) covers no
  // plotted line or marker (stroke-width 2 and more, drawn before it), and no marker (a cross's
  // two lines) covers a text of the figure (tick labels, axis titles).
  d.querySelectorAll('svg').forEach((s, i) => {
    const all = Array.from(s.querySelectorAll('*'));
    const name = 'figure ' + i + ' (' + (s.querySelector('text') || {textContent: '?'}).textContent.trim() + ')';
    const k = all.findIndex(e => e.tagName === 'rect' && e.getAttribute('stroke') === '#B4B4B4');
    const drawn = k < 0 ? all : all.slice(0, k);
    const wide = e => parseFloat(e.getAttribute('stroke-width') || '0') >= 2;
    const segments = [];
    drawn.filter(e => e.tagName === 'polyline' && wide(e)).forEach(e => {
      const p = e.getAttribute('points').trim().split(/\s+/).map(q => q.split(',').map(Number));
      for (let j = 0; j + 1 < p.length; j++) segments.push([p[j][0], p[j][1], p[j + 1][0], p[j + 1][1]]);
      if (p.length === 1) segments.push([p[0][0], p[0][1], p[0][0], p[0][1]]);
    });
    const crosses = drawn.filter(e => e.tagName === 'line' && wide(e))
      .map(e => ['x1', 'y1', 'x2', 'y2'].map(a => Number(e.getAttribute(a))));
    // Whether the segment (x1, y1)–(x2, y2) meets the box [x0, x0 + w] × [y0, y0 + h]
    // (Liang–Barsky).
    const meets = (q, x0, y0, w, h) => {
      let t0 = 0, t1 = 1;
      const dx = q[2] - q[0], dy = q[3] - q[1];
      for (const [p, r] of [[-dx, q[0] - x0], [dx, x0 + w - q[0]], [-dy, q[1] - y0], [dy, y0 + h - q[1]]]) {
        if (p === 0) { if (r < 0) return false; continue; }
        const t = r / p;
        if (p < 0) { if (t > t1) return false; if (t > t0) t0 = t; }
        else { if (t < t0) return false; if (t < t1) t1 = t; }
      }
      return true;
    };
    if (k >= 0) {
      const b = all[k], bx = +b.getAttribute('x'), by = +b.getAttribute('y');
      const bw = +b.getAttribute('width'), bh = +b.getAttribute('height');
      const hit = segments.concat(crosses).find(q => meets(q, bx, by, bw, bh));
      if (hit) out.push(name + ': the legend box covers the data at ' + hit.slice(0, 2).join(','));
    }
    drawn.filter(e => e.tagName === 'text').forEach(t => {
      const r = t.getBBox();
      const hit = crosses.find(q => meets(q, r.x, r.y, r.width, r.height));
      if (hit) out.push(name + ': a marker covers the label "' + t.textContent.trim() + '"');
    });
  });
  // A table's text column keeps a readable width (the contact table's note squeezed to one
  // character per line at 420 px).
  d.querySelectorAll('td').forEach(td => {
    const words = td.textContent.trim().split(/\s+/).length;
    if (words >= 5 && td.getBoundingClientRect().width < 100) out.push('a table cell ' + Math.round(td.getBoundingClientRect().width) + ' px wide: "' + td.textContent.trim().slice(0, 40) + '"');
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
