//! What a key of a world file takes: its dimension and the unit the file writes
//! it in, for the numbers the command line gives it and the units of tables and plots.

use std::path::Path;

use ebt_lang::SourceMap;
use ebt_world::KeyUnit;

use crate::error::Diagnostics;

/// The unit a person reads `key` of the world file in (mm, deg, N); plain SI
/// where the world tells no dimension.
pub(crate) fn key_unit(world: &Path, key: &str, limit: u64) -> ebt_report::Unit {
    ebt_report::Unit::person(given_unit(world, key, limit).dim)
}

/// What the world file at `world` says of `key`: the dimension it takes (found by
/// asking the world: the one unit an override of the key is not refused for) and
/// the unit the file writes it in; nothing for a world that cannot be read.
pub(crate) fn given_unit(world: &Path, key: &str, limit: u64) -> KeyUnit {
    let Some(text) = world_text(world, limit) else {
        return KeyUnit::default();
    };
    let mut sources = SourceMap::default();
    let file = sources.add(world.display().to_string(), text.clone().into());
    ebt_world::key_unit(file, &text, key)
}

/// The warnings of `sets` in the world at `world`: a bare number (SI) for a key the
/// file writes in another unit (`--set misalignment=2` where it writes `0 mm`).
pub(crate) fn set_warnings(world: &Path, sets: &[String], limit: u64) -> Diagnostics {
    Diagnostics {
        sources: SourceMap::default(),
        diags: world_text(world, limit)
            .map(|text| ebt_world::bare_number_warnings(&text, sets))
            .unwrap_or_default(),
    }
}

fn world_text(world: &Path, limit: u64) -> Option<String> {
    String::from_utf8(ebt_lang::read_file(world, limit).ok()?).ok()
}
