// Generators of wide trees for `ebt enumerate`, shared by its benchmark and tests.

/// A cooperative parallel of `n` optional motion branches plus MotionCtrl: each
/// branch is skipped or contributes `A_F.x: 3 N` and `k.z: 500 N/m`, so the tree has
/// 2^n combinations, and the sets of 34 branches or more saturate F_max = 100 N.
pub(crate) fn optional_branches(n: usize) -> String {
    let mut s =
        String::from("skill root { params { gripper: Gripper } processor: Parallel children { ");
    for i in 0..n {
        s.push_str(&format!("b{i}, "));
    }
    s.push_str("MotionCtrl } }\n");
    for i in 0..n {
        s.push_str(&format!(
            "skill b{i} {{ params {{ gripper: Gripper }} pre {{ property(> gripper[ForceNorm] {i} N) }} children {{ ConfigMotion(A_F.x: 3 N, f_F.x: 1 Hz, k.z: 500 N/m) }} }}\n"
        ));
    }
    s
}

/// A tree of `nodes` instances: a cooperative parallel of branches whose guards
/// take four Allen relations on the same zone, three of them on z (so pairs of
/// them contradict and are pruned).
pub(crate) fn wide_tree(nodes: usize) -> String {
    let branches = (nodes - 2) / 2;
    let mut s = String::from(
        "skill root { params { gripper: Gripper, zone: Region } processor: Parallel children { ",
    );
    for i in 0..branches {
        s.push_str(&format!("b{i}, "));
    }
    s.push_str("MotionCtrl } }\n");
    for i in 0..branches {
        let rel = ["dz", "dx", "oz", "pz"][i % 4];
        s.push_str(&format!(
            "skill b{i} {{ params {{ gripper: Gripper, zone: Region }} pre {{ relation(zone, {rel}, gripper) }} children {{ ConfigMotion(k.z: {} N/m, A_F.x: 1 N, f_F.x: 1 Hz) }} }}\n",
            i % 500
        ));
    }
    s
}
