//! The grammar through the library: what each construct parses into.

use ebt_lang::ast::*;
use ebt_lang::units::Dim;

fn parse(src: &str) -> File {
    let loaded = ebt_lang::load_str("t.skill", src.as_bytes());
    let errors: Vec<_> = loaded
        .diags
        .iter()
        .filter(|d| d.is_error())
        .map(|d| d.message.clone())
        .collect();
    assert!(errors.is_empty(), "{src}\n{errors:?}");
    loaded.files.into_iter().next().unwrap().1
}

fn errors(src: &str) -> Vec<String> {
    let loaded = ebt_lang::load_str("t.skill", src.as_bytes());
    loaded
        .diags
        .iter()
        .filter(|d| d.is_error())
        .map(|d| d.message.clone())
        .collect()
}

fn q(f: &File, skill: usize, child: usize, arg: usize) -> (f64, Option<Dim>) {
    let a = &f.decls[skill].children.as_ref().unwrap()[child].args[arg];
    match &a.value {
        ArgValue::Value(Value::Quantity(q)) => (q.value, q.dim),
        other => panic!("not a quantity: {other:?}"),
    }
}

#[test]
fn every_field_of_the_papers_skill_syntax() {
    let f = parse(
        r#"
        # type, name, params, pre, post, processor, children
        skill insert_piston : Insert {
            params { gripper: Gripper, target: Cylinder("bore_2"), force: 80 N, name: "x", on: true, off: [0, 0, 20] cm }
            pre { isGrounded(gripper)  isType(target, Cylinder) }
            post { hasProperty(target, Seated), not relation(target, pix, gripper) }
            processor: Serial*
            children { align, ConfigMotion(k.z: 0 N/m), Wait(5 s) }
        }
        "#,
    );
    let d = &f.decls[0];
    assert_eq!(
        (
            d.kind,
            d.name.text.as_str(),
            d.ty.as_ref().unwrap().text.as_str()
        ),
        (DeclKind::Skill, "insert_piston", "Insert")
    );
    assert_eq!(d.params.len(), 6);
    match &d.params[1].kind {
        ParamKind::Object { ty, label } => {
            assert_eq!(ty.text, "Cylinder");
            assert_eq!(label.as_ref().unwrap().text, "bore_2");
        }
        other => panic!("{other:?}"),
    }
    match &d.params[5].kind {
        ParamKind::Value(Value::Vector { items, .. }) => {
            let v: Vec<f64> = items.iter().map(|q| q.value).collect();
            assert_eq!(v, [0.0, 0.0, 0.2]);
            assert!(items.iter().all(|q| q.dim == Some(Dim::LENGTH)));
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(d.pre.len(), 2);
    assert_eq!(d.post[1].negations, 1);
    assert_eq!(d.post[1].name.text, "relation");
    assert_eq!(d.processor.as_ref().unwrap().name.text, "Serial*");
    let children = d.children.as_ref().unwrap();
    assert_eq!(
        children
            .iter()
            .map(|c| c.name.text.as_str())
            .collect::<Vec<_>>(),
        ["align", "ConfigMotion", "Wait"]
    );
    assert_eq!(children[1].args[0].name.as_ref().unwrap().text, "k.z");
    assert_eq!(q(&f, 0, 2, 0), (5.0, Some(Dim::TIME)));
}

#[test]
fn units_convert_to_si() {
    let f = parse(
        "skill a { children { ConfigMotion(x_off.z: 4 cm, phi_F.y: 90 deg, f_F.x: 2 Hz, kappa.z: 200 N*m/rad, a_max: 100 m/s^2, c_F.z: -80 N), Wait(250 ms) } }",
    );
    let (v, d) = q(&f, 0, 0, 0);
    assert!((v - 0.04).abs() < 1e-15 && d == Some(Dim::LENGTH));
    let (v, d) = q(&f, 0, 0, 1);
    assert!((v - std::f64::consts::FRAC_PI_2).abs() < 1e-15 && d == Some(Dim::ANGLE));
    assert_eq!(q(&f, 0, 0, 2), (2.0, Some(Dim::FREQUENCY)));
    assert_eq!(q(&f, 0, 0, 3), (200.0, Some(Dim::ANGULAR_STIFFNESS)));
    assert_eq!(q(&f, 0, 0, 4), (100.0, Some(Dim::ACCELERATION)));
    assert_eq!(q(&f, 0, 0, 5), (-80.0, Some(Dim::FORCE)));
    assert_eq!(q(&f, 0, 1, 0), (0.25, Some(Dim::TIME)));
}

#[test]
fn all_five_conditions_in_the_papers_notation() {
    let f = parse(
        "skill a { params { x: Gripper, t: Cylinder } pre { isType(x, Gripper) isGrounded(x) hasProperty(x, ForceNorm) property(> x[WrenchNorm] 10) relation(t, dy, x) not not isGrounded(t) } children { MotionCtrl } }",
    );
    let pre = &f.decls[0].pre;
    let names: Vec<&str> = pre.iter().map(|c| c.name.text.as_str()).collect();
    assert_eq!(
        names,
        [
            "isType",
            "isGrounded",
            "hasProperty",
            "property",
            "relation",
            "isGrounded"
        ]
    );
    assert!(matches!(&pre[3].args[0], CondArg::Comparator { op, .. } if op == ">"));
    assert!(
        matches!(&pre[3].args[1], CondArg::Access { object, property, .. } if object.text == "x" && property.text == "WrenchNorm")
    );
    assert_eq!(pre[5].negations, 2);
}

#[test]
fn processors_with_short_forms_and_decorators() {
    let f = parse(
        "skill a { processor: ->* children { MotionCtrl } }
         skill b { processor: ? children { a } }
         skill c { processor: RetryOnFail(NoFail(Selector*), 3) children { b } }",
    );
    assert_eq!(f.decls[0].processor.as_ref().unwrap().name.text, "->*");
    assert_eq!(f.decls[1].processor.as_ref().unwrap().name.text, "?");
    let p = f.decls[2].processor.as_ref().unwrap();
    let args = p.args.as_ref().unwrap();
    assert!(matches!(&args[0], ProcArg::Proc(inner) if inner.name.text == "NoFail"));
    assert!(matches!(&args[1], ProcArg::Number { value, .. } if *value == 3.0));
}

#[test]
fn primitives_uses_library_and_comments() {
    let f = parse(
        r#"library   # for other files
        use "common.skill"
        primitive stop : Stop {
            params { gripper: Gripper }
            post { property(< gripper[Speed] 1 mm/s) }   # its effect
            exec: ConfigMotion(stop: true)
        }"#,
    );
    assert!(f.library.is_some());
    assert_eq!(f.uses[0].path, "common.skill");
    let d = &f.decls[0];
    assert_eq!(d.kind, DeclKind::Primitive);
    assert_eq!(d.exec.as_ref().unwrap().name.text, "ConfigMotion");
    assert_eq!(d.post.len(), 1);
}

#[test]
fn keywords_are_whole_words() {
    let f = parse(
        "skill skillful { children { pre_push, processors } } skill pre_push { children { MotionCtrl } } skill processors { children { Wait(1 s) } }",
    );
    assert_eq!(f.decls.len(), 3);
    assert_eq!(f.decls[0].name.text, "skillful");
}

#[test]
fn a_tab_between_a_number_and_its_unit_is_a_blank() {
    let f = parse(
        "skill a { children { ConfigMotion(x_off.z: 5\tmm, c_F.z: -8 \t N), Wait(2\t\ts) } }",
    );
    assert_eq!(q(&f, 0, 0, 0), (0.005, Some(Dim::LENGTH)));
    assert_eq!(q(&f, 0, 0, 1), (-8.0, Some(Dim::FORCE)));
    assert_eq!(q(&f, 0, 1, 0), (2.0, Some(Dim::TIME)));
    let f = parse(
        "skill a { params { off: [0, 0, 2]\tcm, f: 80\tg: Gripper } children { MotionCtrl } }",
    );
    assert_eq!(
        f.decls[0].params.len(),
        3,
        "a word before a colon is still a name"
    );
    // The unit stays on the number's line.
    assert!(!errors("skill a { children { Wait(5\n s) } }").is_empty());
}

#[test]
fn a_word_before_a_colon_is_a_name_not_a_unit() {
    let f = parse("skill a { params { force: 80  gripper: Gripper } children { MotionCtrl } }");
    assert_eq!(f.decls[0].params.len(), 2);
    assert!(
        matches!(&f.decls[0].params[0].kind, ParamKind::Value(Value::Quantity(q)) if q.dim.is_none())
    );
}

#[test]
fn ast_equality_ignores_positions() {
    let a = parse("skill a { children { MotionCtrl } }");
    let b = parse("\n\n   skill   a {\n children {\n MotionCtrl\n }\n }");
    assert_eq!(a, b);
    assert_ne!(a, parse("skill b { children { MotionCtrl } }"));
}

#[test]
fn strings_take_escapes() {
    let f = parse(r#"skill a { params { t: Cylinder("a \"b\" \\ c") } children { MotionCtrl } }"#);
    match &f.decls[0].params[0].kind {
        ParamKind::Object { label, .. } => assert_eq!(label.as_ref().unwrap().text, r#"a "b" \ c"#),
        other => panic!("{other:?}"),
    }
}

#[test]
fn syntax_errors_resume_at_the_next_item() {
    let e = errors(
        "skill a { children { ) } }\nskill b { oops }\nskill c { children { MotionCtrl } }\n",
    );
    assert_eq!(e.len(), 2, "{e:?}");
    let loaded = ebt_lang::load_str(
        "t.skill",
        b"skill a { oops }\nskill c { children { MotionCtrl } }\n",
    );
    assert_eq!(loaded.files[0].1.decls.len(), 1, "c parses after a's error");
}

#[test]
fn malformed_literals_are_located() {
    assert_eq!(
        errors("skill a { children { Wait(5 sec) } }"),
        ["unknown unit `sec`"]
    );
    assert_eq!(
        errors("skill a { children { ConfigMotion(x_off: [1, 2] m) } }"),
        ["a vector has 3 elements, this one has 2"]
    );
    assert_eq!(
        errors("skill a { children { Wait(1e400 s) } }"),
        ["this number is too large for a 64-bit float"]
    );
}
