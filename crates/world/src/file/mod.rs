//! The world file: its YAML schema, `--set` overrides, and validation into a [`World`].
//!
//! Every value keeps the location it was written at, so that each error names
//! the file, line and column. Numbers are SI, or strings with a unit (`"4 cm"`).

use indexmap::IndexMap;
use nalgebra::{UnitQuaternion, Vector3};
use serde::Deserialize;
use serde_saphyr::{Location, Spanned};

use ebt_lang::units::Dim;
use ebt_lang::{Code, Diagnostic, FileId, SourceMap, Span};

use crate::model::*;

mod blame;
mod bodies;
mod goal;
mod joints;
mod key_unit;
mod objects;
mod overrides;
mod robot;
mod schema;
mod script;
mod validate;
mod values;
mod yaml_span;

pub(crate) use crate::quantity::{QuantityError, parse_quantity};
use blame::blame_sets;
pub use blame::refuses_a_set;
use bodies::pose;
pub use key_unit::{KeyUnit, bare_number_warning, bare_number_warnings, key_unit};
use overrides::apply_set;
use schema::*;
use validate::Validator;
use yaml_span::{span_of, yaml_error};

/// Loads, overrides and validates a world file, drawing its random values from
/// `seed`; errors carry the file's positions.
pub fn load(
    path: &std::path::Path,
    sets: &[String],
    seed: u64,
    max_bytes: u64,
    sources: &mut SourceMap,
) -> Result<World, Vec<Diagnostic>> {
    let name = path.display().to_string();
    let bytes = match ebt_lang::read_file(path, max_bytes) {
        Ok(b) => b,
        Err(e) => {
            return Err(vec![Diagnostic::error(
                Code::Unreadable,
                format!("cannot read `{name}`: {e}"),
            )]);
        }
    };
    let Ok(text) = String::from_utf8(bytes) else {
        return Err(vec![
            Diagnostic::error(Code::NotUtf8, format!("`{name}` is not UTF-8 text"))
                .help("a world file is YAML text"),
        ]);
    };
    let file = sources.add(name, text.clone().into());
    parse_seeded(file, &text, sets, seed)
}

/// Parses world text registered as `file`, with seed 0.
pub fn parse(file: FileId, text: &str, sets: &[String]) -> Result<World, Vec<Diagnostic>> {
    parse_seeded(file, text, sets, 0)
}

/// Parses world text registered as `file`, drawing its random values from `seed`;
/// a world refused only with its `--set`s is refused as the first such argument's fault.
pub fn parse_seeded(
    file: FileId,
    text: &str,
    sets: &[String],
    seed: u64,
) -> Result<World, Vec<Diagnostic>> {
    validated(file, text, sets, seed).map_err(|d| blame_sets(file, text, sets, seed, d))
}

/// The world `text` with `sets` applied, validated, its diagnostics as they are.
fn validated(
    file: FileId,
    text: &str,
    sets: &[String],
    seed: u64,
) -> Result<World, Vec<Diagnostic>> {
    let mut raw: WorldFile = if text.trim().is_empty() {
        WorldFile::default()
    } else {
        serde_saphyr::from_str(text).map_err(|e| vec![yaml_error(file, text, &e)])?
    };
    let mut diags = Vec::new();
    let mut skill_settings = Vec::new();
    for s in sets {
        let applied = match crate::SkillSetting::parse(s) {
            Some(parsed) => parsed.map(|x| skill_settings.push(x)),
            None => apply_set(&mut raw, s),
        };
        if let Err(d) = applied {
            diags.push(d);
        }
    }
    if !diags.is_empty() {
        return Err(diags);
    }
    let mut v = Validator {
        file,
        text,
        diags: Vec::new(),
        values: Vec::new(),
        seed,
    };
    let mut world = v.world(raw);
    world.skill_settings = skill_settings;
    if v.diags.is_empty() {
        Ok(world)
    } else {
        Err(v.diags)
    }
}
