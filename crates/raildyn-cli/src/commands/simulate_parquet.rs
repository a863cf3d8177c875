//! `raildyn simulate --format parquet`: the time series as an Apache Parquet file, one
//! optional DOUBLE column per CSV column (`time_s`, `distance_m`, `speed_m_s`, then
//! [`SystemHistory::columns`]), in one row group, uncompressed; a value that is not finite (the
//! wheel forces of a sample the contact could not evaluate) is a null, as the CSV leaves it
//! empty. Written by the `parquet` crate (Apache Arrow's Rust implementation, its low-level
//! column writer: no Arrow arrays, no compression codecs in the build).

use parquet::basic::{Repetition, Type as PhysicalType};
use parquet::data_type::DoubleType;
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use raildyn::analysis::simulation::SystemHistory;
use std::sync::Arc;

/// The file's bytes.
pub fn parquet(h: &SystemHistory) -> anyhow::Result<Vec<u8>> {
    let mut names = vec![
        "time_s".to_string(),
        "distance_m".to_string(),
        "speed_m_s".to_string(),
    ];
    names.extend(h.columns());
    let fields = names
        .iter()
        .map(|n| {
            Type::primitive_type_builder(n, PhysicalType::DOUBLE)
                .with_repetition(Repetition::OPTIONAL)
                .build()
                .map(Arc::new)
        })
        .collect::<Result<Vec<_>, _>>()?;
    let schema = Arc::new(
        Type::group_type_builder("raildyn_simulation")
            .with_fields(fields)
            .build()?,
    );
    let properties = WriterProperties::builder()
        .set_created_by(format!("raildyn {}", env!("CARGO_PKG_VERSION")))
        .build();
    let mut writer = SerializedFileWriter::new(Vec::new(), schema, Arc::new(properties))?;
    let n_states = h.states.first().map_or(0, Vec::len);
    let fields = raildyn::analysis::simulation::WheelsetRecord::FIELDS.len();
    let mut group = writer.next_row_group()?;
    let mut values = Vec::with_capacity(h.time_s.len());
    let mut levels = Vec::with_capacity(h.time_s.len());
    for j in 0..names.len() {
        values.clear();
        levels.clear();
        for k in 0..h.time_s.len() {
            let v = match j {
                0 => h.time_s[k],
                1 => h.distance_m[k],
                2 => h.speed_m_s[k],
                _ if j - 3 < n_states => h.states[k][j - 3],
                _ => {
                    let f = j - 3 - n_states;
                    h.wheel_forces[k][f / fields].field(f % fields)
                }
            };
            if v.is_finite() {
                values.push(v);
                levels.push(1);
            } else {
                levels.push(0);
            }
        }
        let Some(mut column) = group.next_column()? else {
            anyhow::bail!("the Parquet schema has fewer columns than the series");
        };
        column
            .typed::<DoubleType>()
            .write_batch(&values, Some(&levels), None)?;
        column.close()?;
    }
    group.close()?;
    Ok(writer.into_inner()?)
}
