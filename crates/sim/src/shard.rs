//! Splitting a sweep over processes: shard I of N runs the trials whose global
//! index k has k mod N = I, each with the seed it has in the whole sweep
//! (`merge.rs` puts the parts back together).

/// One shard of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shard {
    /// Which shard, from 0.
    pub index: u64,
    /// Of how many.
    pub count: u64,
}

impl Shard {
    /// The whole sweep.
    pub const WHOLE: Shard = Shard { index: 0, count: 1 };

    /// How many of the global indices `0..total` are this shard's.
    pub fn len(self, total: u64) -> u64 {
        total.saturating_sub(self.index).div_ceil(self.count)
    }

    /// Whether the shard has no trial of `0..total`.
    pub fn is_empty(self, total: u64) -> bool {
        self.len(total) == 0
    }

    /// The `j`-th global index of this shard.
    pub fn nth(self, j: u64) -> u64 {
        self.index + j * self.count
    }
}

/// A stable 64-bit FNV-1a hash of some texts, in hex: the same contents, the same hash.
pub fn content_hash<'a>(texts: impl IntoIterator<Item = &'a str>) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for t in texts {
        for b in t.bytes().chain([0xff]) {
            h ^= u64::from(b);
            h = h.wrapping_mul(0x0100_0000_01b3);
        }
    }
    format!("{h:016x}")
}
