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

/// The 40 per-axis and scalar settings of Table I a branch may set alone, with a
/// value each: 22 of them matter to safety (k, kappa, c_F, c_T, A_F, A_T and the
/// four limits), the rest (goals, offsets, weights, frequencies, phases) do not.
pub(crate) const DISTINCT: [&str; 40] = [
    "x_g.x: 0.1 m", "x_g.y: 0.1 m", "x_g.z: 0.1 m", "x_off.x: 1 cm", "x_off.y: 1 cm",
    "x_off.z: 1 cm", "k.x: 800 N/m", "k.y: 800 N/m", "k.z: 0 N/m", "kappa.x: 1 N*m/rad",
    "kappa.y: 1 N*m/rad", "kappa.z: 1 N*m/rad", "F_w.x: 1 N", "F_w.y: 1 N", "F_w.z: 1 N",
    "A_F.x: 10 N", "A_F.y: 10 N", "A_F.z: 10 N", "f_F.x: 2 Hz", "f_F.y: 2 Hz", "f_F.z: 2 Hz",
    "phi_F.x: 0 deg", "phi_F.y: 90 deg", "phi_F.z: 0 deg", "c_F.x: 5 N", "c_F.y: 5 N",
    "c_F.z: -40 N", "A_T.x: 0.1 N*m", "A_T.y: 0.1 N*m", "A_T.z: 0.1 N*m", "f_T.x: 1 Hz",
    "c_T.x: 0.1 N*m", "c_T.y: 0.1 N*m", "c_T.z: 0.1 N*m", "v_max: 0.2 m/s",
    "a_max: 50 m/s^2", "omega_max: 1 rad/s", "alpha_max: 10 rad/s^2", "f_T.y: 1 Hz",
    "f_T.z: 1 Hz",
];

/// A cooperative parallel of 40 optional branches, each with its own pre-condition
/// and one ConfigMotion setting a parameter no other branch sets.
pub(crate) fn distinct_branches() -> String {
    branches_setting(&DISTINCT)
}

/// 40 optional branches mixing overlapping and disjoint parameters: every other
/// branch sets one of a few shared parameters (k.z, c_F.z, A_F.x, v_max) with its
/// own value, the rest set distinct ones.
pub(crate) fn mixed_branches() -> String {
    let settings: Vec<String> = (0..40)
        .map(|i| {
            if i % 2 == 0 {
                match (i / 2) % 4 {
                    0 => format!("k.z: {} N/m", 100 * (i / 2)),
                    1 => format!("c_F.z: -{} N", 5 + i),
                    2 => format!("A_F.x: {} N", 1 + i % 7),
                    _ => format!("v_max: {} m/s", 0.1 + 0.01 * i as f64),
                }
            } else {
                DISTINCT[i].to_string()
            }
        })
        .collect();
    let refs: Vec<&str> = settings.iter().map(String::as_str).collect();
    branches_setting(&refs)
}

fn branches_setting(settings: &[&str]) -> String {
    let mut s =
        String::from("skill root { params { gripper: Gripper } processor: Parallel children { ");
    for i in 0..settings.len() {
        s.push_str(&format!("b{i}, "));
    }
    s.push_str("MotionCtrl } }\n");
    for (i, set) in settings.iter().enumerate() {
        s.push_str(&format!(
            "skill b{i} {{ params {{ gripper: Gripper }} pre {{ property(> gripper[ForceNorm] {i} N) }} children {{ ConfigMotion({set}) }} }}\n"
        ));
    }
    s
}
