//! The dimension a key has in a world file, for the units of tables and plots.

use std::path::Path;

use ebt_lang::units::Dim;

/// The unit a person reads `key` of the world file in (mm, deg, N); plain SI
/// where [`key_dimension`] finds none.
pub(crate) fn key_unit(world: &Path, key: &str, limit: u64) -> ebt_report::Unit {
    ebt_report::Unit::person(key_dimension(world, key, limit))
}

/// The dimension the world file gives `key`, found by asking it: the first unit an
/// override of the key is not refused for (`--set KEY=1mm`); none for a plain number,
/// an unknown key or a world that cannot be read (then the plots stay in SI).
fn key_dimension(world: &Path, key: &str, limit: u64) -> Option<Dim> {
    const CANDIDATES: [(&str, Dim); 8] = [
        ("m", Dim::LENGTH),
        ("rad", Dim::ANGLE),
        ("N/m", Dim::STIFFNESS),
        ("N", Dim::FORCE),
        ("s", Dim::TIME),
        ("kg", Dim::MASS),
        ("m/s", Dim::VELOCITY),
        ("Hz", Dim::FREQUENCY),
    ];
    let text = String::from_utf8(ebt_lang::read_file(world, limit).ok()?).ok()?;
    let mut sources = ebt_lang::SourceMap::default();
    let file = sources.add(world.display().to_string(), text.clone().into());
    CANDIDATES.iter().find_map(|(unit, dim)| {
        let sets = [format!("{key}=1{unit}")];
        let refused = |d: &ebt_lang::Diagnostic| {
            matches!(d.code, ebt_lang::Code::Dimension | ebt_lang::Code::BadSet)
        };
        match ebt_world::parse(file, &text, &sets) {
            Ok(_) => Some(*dim),
            Err(diags) if !diags.iter().any(refused) => Some(*dim),
            Err(_) => None,
        }
    })
}
