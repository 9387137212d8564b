//! The file's named values and its random values, drawn from the seed.

use super::*;

impl Validator<'_> {
    /// The file's `values`, then its `random` ones drawn from the seed.
    pub(super) fn resolve_values(&mut self, raw: &WorldFile) {
        for (k, v) in &raw.values {
            let (x, dim) = match &v.value {
                RawNum::Num(x) => (*x, None),
                RawNum::Text(t) => parse_quantity(t).unwrap_or_else(|_| {
                    self.err(
                        &v.referenced,
                        Code::WorldValue,
                        format!("value `{k}`: `{t}` is not a number"),
                        "write a number, or a string with a unit",
                    );
                    (0.0, None)
                }),
            };
            if !x.is_finite() {
                self.err(
                    &v.referenced,
                    Code::NotFinite,
                    format!("value `{k}` is not finite"),
                    "NaN and infinity are not physical values",
                );
            }
            self.values.push((k.clone(), x, dim));
        }
        for (k, r) in &raw.random {
            let at = &r.value.uniform.referenced;
            if raw.values.contains_key(k) {
                self.err(
                    &r.referenced,
                    Code::DuplicateValue,
                    format!("`{k}` is both a value and a random value"),
                    "keep one of the two",
                );
                continue;
            }
            let ends: Vec<Result<(f64, Option<Dim>), QuantityError>> = r
                .value
                .uniform
                .value
                .iter()
                .map(|n| match n {
                    RawNum::Num(x) => Ok((*x, None)),
                    RawNum::Text(t) => parse_quantity(t),
                })
                .collect();
            let (lo, hi, dim) = match ends.as_slice() {
                [Ok((lo, d1)), Ok((hi, d2))]
                    if lo.is_finite()
                        && hi.is_finite()
                        && lo <= hi
                        && (d1 == d2 || d1.is_none() || d2.is_none()) =>
                {
                    (*lo, *hi, d1.or(*d2))
                }
                _ => {
                    self.err(
                        at,
                        Code::BadRandom,
                        format!("random value `{k}` needs `uniform: [low, high]` with finite low <= high of one dimension"),
                        "e.g. `direction: { uniform: [0 deg, 360 deg] }`",
                    );
                    continue;
                }
            };
            let x = lo + (hi - lo) * crate::random::unit(crate::random::named(self.seed, k));
            self.values.push((k.clone(), x, dim));
        }
    }
}
