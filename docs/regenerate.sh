#!/usr/bin/env bash
# Regenerates every published number and plot: docs/data/*.json and docs/plots/*.svg.
# Run from the project's root: `bash docs/regenerate.sh` (on 2 cores, 2026-12-24: the sweeps and plots
# 70 min with the failure replays run beside them, which alone took 35 min; since cycles end early,
# the sweeps, plots and runs alone 28 min; 2026-12-25: experiment D's three sweeps 3.5 min, the four
# robustness studies (500 trials each, no early end under sensor noise) 3 to 11 min each, about 31 min).
# docs/reproduction.md shows each command where it discusses its result, and
# tests/integration/published.rs keeps the two in step: it re-runs one bin of every
# sweep below with its seed and checks the counts equal the file's.
set -euo pipefail
cd "$(dirname "$0")/.."
[ -n "${EBT:-}" ] || cargo build --release --locked
# EBT=PATH runs another build (a copy, so that rebuilding meanwhile changes nothing).
ebt() { "${EBT:-target/release/ebt}" "$@"; }

# The operating point's Fig. 8 timeline (docs/operating-point.md): one run per experiment at its
# bin's centre, C with the big end widened to 74 mm so that its rod strikes the deck (3.1 mm margin).
ebt run skills/insert_a.skill --world worlds/piston.yaml --set misalignment=0.5mm --seed 1 --trace docs/data/timeline_a.csv --precision 6 || true
ebt run skills/insert_b.skill --world worlds/piston.yaml --set misalignment=1.5mm --seed 1 --trace docs/data/timeline_b.csv --precision 6 || true
ebt run skills/insert_c.skill --world worlds/piston.yaml --set misalignment=3.5mm --set big_end.size.x=74mm --seed 1 --trace docs/data/timeline_c.csv --precision 6 || true
# The files the point lives in: tests/integration/timeline.rs fails when one changes without this.
sha256sum worlds/piston.yaml skills/insertion.skill skills/insert_a.skill skills/insert_b.skill skills/insert_c.skill > docs/data/operating_point.sha256

# Table II: the default piston world (the gripper starts 5 cm off the believed axis), 100 trials a
# cell from each of three seeds; A, B and C share each trial's seed (paired).
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 1 --format json > docs/data/table2_a.json
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 1 --format json > docs/data/table2_b.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 1 --format json > docs/data/table2_c.json
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 2 --format json > docs/data/table2_a_s2.json
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 2 --format json > docs/data/table2_b_s2.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 2 --format json > docs/data/table2_c_s2.json
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 3 --format json > docs/data/table2_a_s3.json
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 3 --format json > docs/data/table2_b_s3.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 3 --format json > docs/data/table2_c_s3.json
# The rows compared trial by trial (ebt compare): B against A, C against B, each seed and pooled.
ebt compare docs/data/table2_a.json docs/data/table2_b.json docs/data/table2_a_s2.json docs/data/table2_b_s2.json docs/data/table2_a_s3.json docs/data/table2_b_s3.json --format json > docs/data/table2_ab.json
ebt compare docs/data/table2_b.json docs/data/table2_c.json docs/data/table2_b_s2.json docs/data/table2_c_s2.json docs/data/table2_b_s3.json docs/data/table2_c_s3.json --format json > docs/data/table2_bc.json
ebt curve docs/data/table2_a.json docs/data/table2_b.json docs/data/table2_c.json --title "Table II, seed 1: success over misalignment (mm), 100 trials a bin, 95 % Wilson bands" -o docs/plots/table2.svg

# Experiment D (docs/reproduction.md, "Experiment D"): C's branches and a spiral search, on the
# trials of A, B and C (the same seeds), compared with C trial by trial.
ebt sweep skills/insert_d.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 1 --format json > docs/data/table2_d.json
ebt sweep skills/insert_d.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 2 --format json > docs/data/table2_d_s2.json
ebt sweep skills/insert_d.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 100 --seed 3 --format json > docs/data/table2_d_s3.json
ebt compare docs/data/table2_c.json docs/data/table2_d.json docs/data/table2_c_s2.json docs/data/table2_d_s2.json docs/data/table2_c_s3.json docs/data/table2_d_s3.json --format json > docs/data/table2_cd.json
ebt curve docs/data/table2_a.json docs/data/table2_b.json docs/data/table2_c.json docs/data/table2_d.json --title "Table II and experiment D, seed 1: success over misalignment (mm), 100 trials a bin, 95 % Wilson bands" -o docs/plots/table2_d.svg

# Experiment C with the paper's CheckCollision read literally (the offset alone).
ebt sweep skills/insert_c_literal.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 20 --seed 1 --format json > docs/data/table2_c_literal.json

# Eq. 5 read literally: the constant components of alive contributions sum (robot.constants=sum).
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --set robot.constants=sum --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 20 --seed 1 --format json > docs/data/table2_sum_c.json
ebt sweep skills/insert_c_literal.skill --world worlds/piston.yaml --set robot.constants=sum --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 20 --seed 1 --format json > docs/data/table2_sum_c_literal.json

# Table II with the gripper starting above the believed axis: no arm motion to swing the rod.
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --set start_offset=0 --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 20 --seed 1 --format json > docs/data/table2_still_a.json
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --set start_offset=0 --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 20 --seed 1 --format json > docs/data/table2_still_b.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --set start_offset=0 --vary misalignment=0..5mm --bins 0,1mm,2mm,5mm --trials 20 --seed 1 --format json > docs/data/table2_still_c.json

# The start offset: how far the arm travels before it pushes (misalignment 0-2 mm at random).
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary start_offset=0..10cm --bins 0,1cm,2cm,3cm,4cm,5cm,6cm,8cm,10cm --trials 20 --seed 1 --format json > docs/data/offset_a.json
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary start_offset=0..10cm --bins 0,1cm,2cm,3cm,4cm,5cm,6cm,8cm,10cm --trials 20 --seed 1 --format json > docs/data/offset_b.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary start_offset=0..10cm --bins 0,1cm,2cm,3cm,4cm,5cm,6cm,8cm,10cm --trials 20 --seed 1 --format json > docs/data/offset_c.json
ebt curve docs/data/offset_a.json docs/data/offset_b.json docs/data/offset_c.json --title "Start offset sweep: success over the gripper's start offset (mm), misalignment 0-2 mm" -o docs/plots/offset_curve.svg

# Shake's search radius against the lateral stiffness: B and C at 3.5 mm, the gripper over the axis.
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --set start_offset=0 --set misalignment=3.5mm --vary lateral_stiffness=500..5000 --bins 500,1000,2000,3000,4000,5000 --trials 20 --seed 1 --format json > docs/data/stiffness_b.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --set start_offset=0 --set misalignment=3.5mm --vary lateral_stiffness=500..5000 --bins 500,1000,2000,3000,4000,5000 --trials 20 --seed 1 --format json > docs/data/stiffness_c.json
ebt curve docs/data/stiffness_b.json docs/data/stiffness_c.json --title "Lateral stiffness sweep: success at 3.5 mm misalignment over k (N/m), gripper over the axis" -o docs/plots/stiffness_curve.svg

# Success over misalignment at 0.25 mm resolution, default world.
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,0.25mm,0.5mm,0.75mm,1mm,1.25mm,1.5mm,1.75mm,2mm,2.5mm,3mm,3.5mm,4mm,4.5mm,5mm --trials 20 --seed 1 --format json > docs/data/fine_a.json
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,0.25mm,0.5mm,0.75mm,1mm,1.25mm,1.5mm,1.75mm,2mm,2.5mm,3mm,3.5mm,4mm,4.5mm,5mm --trials 20 --seed 1 --format json > docs/data/fine_b.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins 0,0.25mm,0.5mm,0.75mm,1mm,1.25mm,1.5mm,1.75mm,2mm,2.5mm,3mm,3.5mm,4mm,4.5mm,5mm --trials 20 --seed 1 --format json > docs/data/fine_c.json
ebt curve docs/data/fine_a.json docs/data/fine_b.json docs/data/fine_c.json --title "Table II at 0.25 mm resolution: success over misalignment, 20 trials per bin, seed 1" -o docs/plots/table2_curve.svg

# The injected swing, with the gripper starting above the axis to isolate it.
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --set start_offset=0 --vary swing=0..0.4 --bins 0,0.05,0.075,0.1,0.125,0.15,0.2,0.25,0.3,0.4 --trials 20 --seed 1 --format json > docs/data/swing_b.json
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --set start_offset=0 --vary swing=0..0.4 --bins 0,0.05,0.075,0.1,0.125,0.15,0.2,0.25,0.3,0.4 --trials 20 --seed 1 --format json > docs/data/swing_c.json
ebt curve docs/data/swing_b.json docs/data/swing_c.json --title "Rod swing sweep: success and rod strikes over the initial swing (deg), misalignment 0-2 mm" -o docs/plots/swing_curve.svg

# Where the paper holds: maps of success over misalignment and one parameter, A, B and C,
# 10 trials per cell (docs/reproduction.md, "Sensitivity maps").
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary lateral_stiffness=500..5000 --bins lateral_stiffness=500,1000,2000,3500,5000 --trials 10 --seed 1 --format json > docs/data/map_stiffness_a.json
ebt map docs/data/map_stiffness_a.json --title "Lateral stiffness (N/m) x misalignment: experiment A, 10 trials per cell" -o docs/plots/map_stiffness_a.svg
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary lateral_stiffness=500..5000 --bins lateral_stiffness=500,1000,2000,3500,5000 --trials 10 --seed 1 --format json > docs/data/map_stiffness_b.json
ebt map docs/data/map_stiffness_b.json --title "Lateral stiffness (N/m) x misalignment: experiment B, 10 trials per cell" -o docs/plots/map_stiffness_b.svg
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary lateral_stiffness=500..5000 --bins lateral_stiffness=500,1000,2000,3500,5000 --trials 10 --seed 1 --format json > docs/data/map_stiffness_c.json
ebt map docs/data/map_stiffness_c.json --title "Lateral stiffness (N/m) x misalignment: experiment C, 10 trials per cell" -o docs/plots/map_stiffness_c.svg
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary piston.body.friction=0.02..0.3 --bins piston.body.friction=0.02,0.05,0.1,0.2,0.3 --trials 10 --seed 1 --format json > docs/data/map_friction_a.json
ebt map docs/data/map_friction_a.json --title "Piston-bore friction (Min rule) x misalignment: experiment A, 10 trials per cell" -o docs/plots/map_friction_a.svg
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary piston.body.friction=0.02..0.3 --bins piston.body.friction=0.02,0.05,0.1,0.2,0.3 --trials 10 --seed 1 --format json > docs/data/map_friction_b.json
ebt map docs/data/map_friction_b.json --title "Piston-bore friction (Min rule) x misalignment: experiment B, 10 trials per cell" -o docs/plots/map_friction_b.svg
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary piston.body.friction=0.02..0.3 --bins piston.body.friction=0.02,0.05,0.1,0.2,0.3 --trials 10 --seed 1 --format json > docs/data/map_friction_c.json
ebt map docs/data/map_friction_c.json --title "Piston-bore friction (Min rule) x misalignment: experiment C, 10 trials per cell" -o docs/plots/map_friction_c.svg
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary block.body.chamfer=0.2mm..1mm --bins block.body.chamfer=0.2mm,0.4mm,0.55mm,0.75mm,1mm --trials 10 --seed 1 --format json > docs/data/map_chamfer_a.json
ebt map docs/data/map_chamfer_a.json --title "Bore chamfer (mm) x misalignment: experiment A, 10 trials per cell" -o docs/plots/map_chamfer_a.svg
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary block.body.chamfer=0.2mm..1mm --bins block.body.chamfer=0.2mm,0.4mm,0.55mm,0.75mm,1mm --trials 10 --seed 1 --format json > docs/data/map_chamfer_b.json
ebt map docs/data/map_chamfer_b.json --title "Bore chamfer (mm) x misalignment: experiment B, 10 trials per cell" -o docs/plots/map_chamfer_b.svg
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary block.body.chamfer=0.2mm..1mm --bins block.body.chamfer=0.2mm,0.4mm,0.55mm,0.75mm,1mm --trials 10 --seed 1 --format json > docs/data/map_chamfer_c.json
ebt map docs/data/map_chamfer_c.json --title "Bore chamfer (mm) x misalignment: experiment C, 10 trials per cell" -o docs/plots/map_chamfer_c.svg
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary start_offset=0..10cm --bins start_offset=0,2cm,5cm,7.5cm,10cm --trials 10 --seed 1 --format json > docs/data/map_offset_a.json
ebt map docs/data/map_offset_a.json --title "Start offset (mm) x misalignment: experiment A, 10 trials per cell" -o docs/plots/map_offset_a.svg
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary start_offset=0..10cm --bins start_offset=0,2cm,5cm,7.5cm,10cm --trials 10 --seed 1 --format json > docs/data/map_offset_b.json
ebt map docs/data/map_offset_b.json --title "Start offset (mm) x misalignment: experiment B, 10 trials per cell" -o docs/plots/map_offset_b.svg
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary start_offset=0..10cm --bins start_offset=0,2cm,5cm,7.5cm,10cm --trials 10 --seed 1 --format json > docs/data/map_offset_c.json
ebt map docs/data/map_offset_c.json --title "Start offset (mm) x misalignment: experiment C, 10 trials per cell" -o docs/plots/map_offset_c.svg
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary big_end.size.x=56mm..78mm --bins big_end.size.x=56mm,62mm,68mm,74mm,78mm --trials 10 --seed 1 --format json > docs/data/map_big_end_a.json
ebt map docs/data/map_big_end_a.json --title "Big end width across the swing (mm) x misalignment: experiment A, 10 trials per cell" -o docs/plots/map_big_end_a.svg
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary big_end.size.x=56mm..78mm --bins big_end.size.x=56mm,62mm,68mm,74mm,78mm --trials 10 --seed 1 --format json > docs/data/map_big_end_b.json
ebt map docs/data/map_big_end_b.json --title "Big end width across the swing (mm) x misalignment: experiment B, 10 trials per cell" -o docs/plots/map_big_end_b.svg
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary big_end.size.x=56mm..78mm --bins big_end.size.x=56mm,62mm,68mm,74mm,78mm --trials 10 --seed 1 --format json > docs/data/map_big_end_c.json
ebt map docs/data/map_big_end_c.json --title "Big end width across the swing (mm) x misalignment: experiment C, 10 trials per cell" -o docs/plots/map_big_end_c.svg
# Push's force (a literal of skills/insertion.skill, replaced per trial with --set skill.push.c_F.z).
ebt sweep skills/insert_a.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary skill.push.c_F.z=-120N..-40N --bins skill.push.c_F.z=-120N,-100N,-80N,-60N,-40N --trials 10 --seed 1 --format json > docs/data/map_push_a.json
ebt map docs/data/map_push_a.json --title "Push force c_F.z (N) x misalignment: experiment A, 10 trials per cell" -o docs/plots/map_push_a.svg
ebt sweep skills/insert_b.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary skill.push.c_F.z=-120N..-40N --bins skill.push.c_F.z=-120N,-100N,-80N,-60N,-40N --trials 10 --seed 1 --format json > docs/data/map_push_b.json
ebt map docs/data/map_push_b.json --title "Push force c_F.z (N) x misalignment: experiment B, 10 trials per cell" -o docs/plots/map_push_b.svg
ebt sweep skills/insert_c.skill --world worlds/piston.yaml --vary misalignment=0..5mm --bins misalignment=0,1mm,2mm,5mm --vary skill.push.c_F.z=-120N..-40N --bins skill.push.c_F.z=-120N,-100N,-80N,-60N,-40N --trials 10 --seed 1 --format json > docs/data/map_push_c.json
ebt map docs/data/map_push_c.json --title "Push force c_F.z (N) x misalignment: experiment C, 10 trials per cell" -o docs/plots/map_push_c.svg

# Robustness over every uncertain parameter at once (docs/reproduction.md; the ranges are
# docs/operating-point.md's Sec. 7): A, B, C and D on the same 500 worlds, D paired with C.
ebt robustness skills/insert_a.skill --world worlds/piston.yaml --draw misalignment=0..5mm --draw lateral_stiffness=500..5000 --draw piston.body.friction=0.02..0.3 --draw block.body.chamfer=0.2..1mm --draw block.body.radius=40.02..40.2mm --draw start_offset=0..10cm --draw big_end.body.mass=0.15..0.6kg --draw robot.force_noise=0..2N --trials 500 --seed 1 --format json > docs/data/robustness_a.json
ebt robustness skills/insert_b.skill --world worlds/piston.yaml --draw misalignment=0..5mm --draw lateral_stiffness=500..5000 --draw piston.body.friction=0.02..0.3 --draw block.body.chamfer=0.2..1mm --draw block.body.radius=40.02..40.2mm --draw start_offset=0..10cm --draw big_end.body.mass=0.15..0.6kg --draw robot.force_noise=0..2N --trials 500 --seed 1 --format json > docs/data/robustness_b.json
ebt robustness skills/insert_c.skill --world worlds/piston.yaml --draw misalignment=0..5mm --draw lateral_stiffness=500..5000 --draw piston.body.friction=0.02..0.3 --draw block.body.chamfer=0.2..1mm --draw block.body.radius=40.02..40.2mm --draw start_offset=0..10cm --draw big_end.body.mass=0.15..0.6kg --draw robot.force_noise=0..2N --trials 500 --seed 1 --format json > docs/data/robustness_c.json
ebt robustness skills/insert_d.skill --world worlds/piston.yaml --draw misalignment=0..5mm --draw lateral_stiffness=500..5000 --draw piston.body.friction=0.02..0.3 --draw block.body.chamfer=0.2..1mm --draw block.body.radius=40.02..40.2mm --draw start_offset=0..10cm --draw big_end.body.mass=0.15..0.6kg --draw robot.force_noise=0..2N --trials 500 --seed 1 --format json > docs/data/robustness_d.json
ebt compare docs/data/robustness_c.json docs/data/robustness_d.json --format json > docs/data/robustness_cd.json
ebt indices docs/data/robustness_a.json docs/data/robustness_b.json docs/data/robustness_c.json docs/data/robustness_d.json --title "Eight parameters off at once, 500 worlds: first-order Sobol indices, 95 % intervals" -o docs/plots/robustness.svg

# Fig. 8: single runs, the timeline's (docs/operating-point.md); B on C's rod strike, without CheckCollision.
ebt run skills/insert_a.skill --world worlds/piston.yaml --set misalignment=0.5mm --seed 1 --plot docs/plots/insert_a.svg
ebt run skills/insert_b.skill --world worlds/piston.yaml --set misalignment=1.5mm --seed 1 --plot docs/plots/insert_b.svg
ebt run skills/insert_c.skill --world worlds/piston.yaml --set misalignment=3.5mm --set big_end.size.x=74mm --seed 1 --plot docs/plots/insert_c.svg || true
ebt run skills/insert_b.skill --world worlds/piston.yaml --set misalignment=3.5mm --set big_end.size.x=74mm --seed 1 --max-time 20 --plot docs/plots/insert_b_rod.svg || true

# Table II's failed trials, each replayed to the time limit and classified by how it ended (ebt
# failures), the three seeds pooled; a replay that does not fail as its sweep recorded stops the script.
ebt failures docs/data/table2_a.json docs/data/table2_a_s2.json docs/data/table2_a_s3.json --format json > docs/data/failures_a.json
ebt failures docs/data/table2_b.json docs/data/table2_b_s2.json docs/data/table2_b_s3.json --format json > docs/data/failures_b.json
ebt failures docs/data/table2_c.json docs/data/table2_c_s2.json docs/data/table2_c_s3.json --format json > docs/data/failures_c.json
