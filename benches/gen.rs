// Generator of large valid skill files, shared by the benchmark and the `gen_skills` example.

/// One skill of the generated file; about 420 bytes.
fn skill(i: usize, count: usize, out: &mut String) {
    use std::fmt::Write;
    let (l, r) = (2 * i, 2 * i + 1);
    let _ = writeln!(out, "# skill {i} of the generated tree");
    let _ = writeln!(out, "skill s{i} : Generated{} {{", i % 7);
    let _ = writeln!(
        out,
        "    params {{ gripper: Gripper, target: Cylinder, zone: Region }}"
    );
    let _ = writeln!(
        out,
        "    pre {{ isGrounded(gripper)  property(> gripper[ForceNorm] {} N)  relation(zone, dz, gripper) }}",
        i % 50
    );
    let _ = writeln!(out, "    post {{ not relation(target, px, gripper) }}");
    let proc = ["Serial", "Selector*", "Parallel", "RetryOnFail(Serial*, 3)"][i % 4];
    let _ = writeln!(out, "    processor: {proc}");
    let mut children = Vec::new();
    for c in [l, r] {
        if c <= count {
            children.push(format!("s{c}"));
        }
    }
    children.push(format!(
        "ConfigMotion(x_g: target, k.z: {} N/m, c_F.z: -{} N, phi_F.y: 90 deg)",
        i % 900,
        i % 80
    ));
    if i == 1 {
        children.push("MotionCtrl".into());
    } else {
        children.push(format!("Wait({} ms)", i % 1000));
    }
    let _ = writeln!(out, "    children {{ {} }}", children.join(", "));
    let _ = writeln!(out, "}}\n");
}

/// A valid skill file of at least `bytes` bytes.
pub(crate) fn generate(bytes: usize) -> String {
    let mut probe = String::new();
    skill(1000, 2000, &mut probe);
    let count = (bytes / probe.len()).max(1) + 1;
    let mut out = String::with_capacity(bytes + probe.len());
    for i in 1..=count {
        skill(i, count, &mut out);
    }
    out
}
