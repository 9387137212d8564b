//! Which trials of a shard are done, as sorted ranges of shard-local indices: a
//! checkpoint stays small whatever order the trials finish in.

/// Half-open ranges `[from, to)` of finished shard-local trial indices, sorted and disjoint.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Done {
    ranges: Vec<[u64; 2]>,
}

impl Done {
    /// From ranges as a partial result writes them; `None` if they overlap or are unsorted.
    pub fn from_ranges(ranges: Vec<[u64; 2]>) -> Option<Done> {
        let ok = ranges.iter().all(|r| r[0] < r[1]) && ranges.windows(2).all(|w| w[0][1] < w[1][0]);
        ok.then_some(Done { ranges })
    }

    /// The ranges, for a partial result.
    pub fn ranges(&self) -> &[[u64; 2]] {
        &self.ranges
    }

    /// Whether trial `j` is done.
    pub fn contains(&self, j: u64) -> bool {
        let i = self.ranges.partition_point(|r| r[1] <= j);
        self.ranges.get(i).is_some_and(|r| r[0] <= j)
    }

    /// How many trials are done.
    pub fn len(&self) -> u64 {
        self.ranges.iter().map(|r| r[1] - r[0]).sum()
    }

    /// Whether no trial is done.
    pub fn is_empty(&self) -> bool {
        self.ranges.is_empty()
    }

    /// Marks trials `from..to` done, after every trial done so far.
    pub(crate) fn push(&mut self, from: u64, to: u64) {
        match self.ranges.last_mut() {
            _ if from >= to => {}
            Some(last) if last[1] == from => last[1] = to,
            _ => self.ranges.push([from, to]),
        }
    }

    /// Marks trial `j` done.
    pub fn insert(&mut self, j: u64) {
        let i = self.ranges.partition_point(|r| r[1] < j);
        match self.ranges.get_mut(i) {
            Some(r) if r[0] <= j && j < r[1] => {}
            Some(r) if r[1] == j => {
                r[1] = j + 1;
                if self.ranges.get(i + 1).is_some_and(|n| n[0] == j + 1) {
                    self.ranges[i][1] = self.ranges[i + 1][1];
                    self.ranges.remove(i + 1);
                }
            }
            Some(r) if r[0] == j + 1 => r[0] = j,
            _ => self.ranges.insert(i, [j, j + 1]),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_merge_in_any_order() {
        let mut d = Done::default();
        for j in [5, 1, 0, 3, 2, 7, 4, 9, 8, 6] {
            d.insert(j);
            d.insert(j);
        }
        assert_eq!(d.ranges(), &[[0, 10]]);
        let mut d = Done::default();
        for j in [4, 2, 6] {
            d.insert(j);
        }
        assert_eq!(d.ranges(), &[[2, 3], [4, 5], [6, 7]]);
        assert!(d.contains(4) && !d.contains(3) && !d.contains(7));
        d.insert(3);
        d.insert(5);
        assert_eq!(d.ranges(), &[[2, 7]]);
        assert_eq!(d.len(), 5);
    }
}
