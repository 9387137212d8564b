//! `ebt tree --format btcpp`: BehaviorTree.CPP v4 XML, read back with an XML parser.
//! Every export must be well-formed, define every tree a SubTree names, use
//! BT.CPP's own nodes only with their ports, and declare each custom node in
//! `<TreeNodesModel>` with exactly the ports its uses write. The mapping itself
//! (docs/btcpp.md) is checked node by node on small files; tests/readers/btcpp.sh
//! has BT.CPP load and tick the export.

use std::collections::{BTreeMap, BTreeSet};

use roxmltree::{Document, Node};

use crate::binary::ebt;
use crate::cli::tempdir;

/// BT.CPP's nodes that the export uses, with the attributes each may carry.
const BUILTIN: &[(&str, &[&str])] = &[
    ("ReactiveSequence", &["name"]),
    ("Sequence", &["name"]),
    ("ReactiveFallback", &["name"]),
    ("Fallback", &["name"]),
    ("Parallel", &["name", "success_count", "failure_count"]),
    ("IfThenElse", &["name"]),
    ("Inverter", &["name"]),
    ("ForceSuccess", &["name"]),
    ("RetryUntilSuccessful", &["name", "num_attempts"]),
    ("Timeout", &["name", "msec"]),
    ("AlwaysFailure", &["name", "_skipIf"]),
    ("SetBlackboard", &["name", "output_key", "value"]),
];

fn export(args: &[&str]) -> String {
    let mut all = vec!["tree"];
    all.extend_from_slice(args);
    all.extend_from_slice(&["--format", "btcpp"]);
    let run = ebt(&all);
    assert_eq!(run.code, 0, "ebt {}: {}", all.join(" "), run.stderr);
    assert!(run.stderr.is_empty(), "{}", run.stderr);
    run.stdout
}

fn elements<'a, 'i>(n: Node<'a, 'i>) -> impl Iterator<Item = Node<'a, 'i>> {
    n.children().filter(Node::is_element)
}

fn named<'a, 'i>(n: Node<'a, 'i>, tag: &str) -> Vec<Node<'a, 'i>> {
    elements(n).filter(|c| c.tag_name().name() == tag).collect()
}

fn attrs(n: Node<'_, '_>) -> BTreeMap<String, String> {
    n.attributes()
        .map(|a| (a.name().to_string(), a.value().to_string()))
        .collect()
}

fn valid_port(name: &str) -> bool {
    name.starts_with(|c: char| c.is_ascii_alphabetic())
        && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Checks an export as BT.CPP and Groot2 read it, and returns its document.
fn check(xml: &str) -> Document<'_> {
    let doc = Document::parse(xml).unwrap_or_else(|e| panic!("not well-formed: {e}\n{xml}"));
    let root = doc.root_element();
    assert_eq!(root.tag_name().name(), "root");
    assert_eq!(root.attribute("BTCPP_format"), Some("4"));
    let trees = trees(root);
    let main = root.attribute("main_tree_to_execute").expect("a main tree");
    assert!(
        trees.contains_key(main),
        "the main tree {main} is not defined"
    );
    let declared = declared(root, &trees);
    let mut used: BTreeMap<&str, BTreeSet<String>> = BTreeMap::new();
    let mut referenced = BTreeSet::from([main]);
    for tree in trees.values() {
        assert_eq!(elements(*tree).count(), 1, "a tree has one root node");
        for n in tree.descendants().filter(Node::is_element).skip(1) {
            let tag = n.tag_name().name();
            if tag == "SubTree" {
                referenced.insert(check_subtree(n, &trees, &declared));
            } else if let Some((_, allowed)) = BUILTIN.iter().find(|(t, _)| *t == tag) {
                check_builtin(n, allowed);
            } else {
                assert!(
                    declared.custom.contains_key(tag),
                    "{tag} is used but not in TreeNodesModel"
                );
                assert_eq!(elements(n).count(), 0, "{tag} is a leaf");
                let ports = used.entry(tag).or_default();
                ports.extend(attrs(n).into_keys().filter(|k| k != "name"));
            }
        }
    }
    assert_eq!(
        referenced,
        trees.keys().copied().collect(),
        "every tree is the main one or a SubTree's"
    );
    for (id, (_, ports)) in &declared.custom {
        assert_eq!(
            used.get(id),
            Some(ports),
            "{id}: the ports used against the model's"
        );
    }
    doc
}

/// The `<BehaviorTree>`s by ID, each ID once.
fn trees<'a, 'i>(root: Node<'a, 'i>) -> BTreeMap<&'a str, Node<'a, 'i>> {
    let trees: BTreeMap<&str, Node> = named(root, "BehaviorTree")
        .into_iter()
        .map(|t| (t.attribute("ID").expect("a tree has an ID"), t))
        .collect();
    assert_eq!(
        trees.len(),
        named(root, "BehaviorTree").len(),
        "tree IDs repeat"
    );
    trees
}

/// What `<TreeNodesModel>` declares.
struct Declared<'a> {
    /// Each custom node's kind (`Action` or `Condition`) and ports.
    custom: BTreeMap<&'a str, (&'a str, BTreeSet<String>)>,
    /// Each modelled SubTree's ports.
    subtree_ports: BTreeMap<&'a str, BTreeSet<String>>,
}

/// Reads the one `<TreeNodesModel>`: each model once, with valid port names, a
/// SubTree model only for a defined tree.
fn declared<'a>(root: Node<'a, '_>, trees: &BTreeMap<&str, Node>) -> Declared<'a> {
    let models = named(root, "TreeNodesModel");
    assert_eq!(models.len(), 1, "one TreeNodesModel");
    let mut d = Declared {
        custom: BTreeMap::new(),
        subtree_ports: BTreeMap::new(),
    };
    for m in elements(models[0]) {
        let id = m.attribute("ID").expect("a model has an ID");
        let kind = m.tag_name().name();
        let port = if kind == "SubTree" {
            "inout_port"
        } else {
            "input_port"
        };
        let ports: BTreeSet<String> = elements(m)
            .map(|p| {
                assert_eq!(p.tag_name().name(), port, "{id}");
                p.attribute("name").expect("a port has a name").to_string()
            })
            .collect();
        assert!(ports.iter().all(|p| valid_port(p)), "{id}: {ports:?}");
        if kind == "SubTree" {
            assert!(
                trees.contains_key(id),
                "a model for the undefined tree {id}"
            );
            assert!(
                d.subtree_ports.insert(id, ports).is_none(),
                "{id} modelled twice"
            );
        } else {
            assert!(matches!(kind, "Action" | "Condition"), "{kind} {id}");
            assert!(
                d.custom.insert(id, (kind, ports)).is_none(),
                "{id} modelled twice"
            );
        }
    }
    d
}

/// A SubTree names a defined tree, remaps automatically, binds only its model's
/// ports and has no children; returns the tree's ID.
fn check_subtree<'a>(
    n: Node<'a, '_>,
    trees: &BTreeMap<&str, Node>,
    declared: &Declared,
) -> &'a str {
    let id = n.attribute("ID").expect("a SubTree names its tree");
    assert!(trees.contains_key(id), "SubTree {id} is not defined");
    assert_eq!(n.attribute("_autoremap"), Some("true"), "{id}");
    for k in attrs(n)
        .keys()
        .filter(|k| !matches!(k.as_str(), "ID" | "name" | "_autoremap"))
    {
        let model = declared
            .subtree_ports
            .get(id)
            .unwrap_or_else(|| panic!("{id} binds {k} without a model"));
        assert!(
            model.contains(k),
            "SubTree {id} binds {k}, not one of {model:?}"
        );
    }
    assert_eq!(elements(n).count(), 0);
    id
}

/// One of BT.CPP's own nodes: only the attributes it takes, as many children as it has.
fn check_builtin(n: Node<'_, '_>, allowed: &[&str]) {
    let tag = n.tag_name().name();
    for k in attrs(n).keys() {
        assert!(allowed.contains(&k.as_str()), "{tag} has no port {k}");
    }
    let kids = elements(n).count();
    match tag {
        "IfThenElse" => assert_eq!(kids, 3),
        "Inverter" | "ForceSuccess" | "RetryUntilSuccessful" | "Timeout" => {
            assert_eq!(kids, 1, "{tag}");
        }
        "AlwaysFailure" | "SetBlackboard" => assert_eq!(kids, 0),
        _ => assert!(kids > 0, "{tag} without children"),
    }
}

/// The root node of the tree `id` of an export.
fn tree_node<'a, 'i>(doc: &'a Document<'i>, id: &str) -> Node<'a, 'i> {
    let t = named(doc.root_element(), "BehaviorTree")
        .into_iter()
        .find(|t| t.attribute("ID") == Some(id))
        .unwrap_or_else(|| panic!("no tree {id}"));
    elements(t).next().unwrap()
}

#[test]
fn the_shipped_skills_export_checked_trees() {
    for file in [
        "skills/insert.skill",
        "skills/insert_c.skill",
        "skills/circular_search.skill",
        "skills/guarded_search.skill",
        "skills/screwing.skill",
    ] {
        let xml = export(&[file]);
        let doc = check(&xml);
        let root = doc.root_element();
        let ids: BTreeSet<&str> = named(root, "BehaviorTree")
            .iter()
            .filter_map(|t| t.attribute("ID"))
            .collect();
        // One tree per skill that `ebt tree` draws (a skill's line names its processor).
        let drawn = ebt(&["tree", file]).stdout;
        let skills: BTreeSet<&str> = drawn
            .lines()
            .map(|l| l.trim_start_matches(['│', '├', '└', '─', ' ']))
            .filter(|l| l.contains("  [") || l.contains("  primitive "))
            .filter_map(|l| l.split(' ').next())
            .collect();
        assert_eq!(ids, skills, "{file}");
    }
    let library = export(&["skills/motions.skill", "--skill", "circle"]);
    let doc = check(&library);
    assert_eq!(
        doc.root_element().attribute("main_tree_to_execute"),
        Some("circle")
    );
}

#[test]
fn insert_maps_as_docs_btcpp_md_says() {
    let xml = export(&["skills/insert.skill"]);
    let doc = check(&xml);
    // The root: its pre-conditions guard a cooperative Parallel.
    let root = tree_node(&doc, "insert_piston");
    assert_eq!(root.tag_name().name(), "IfThenElse");
    let [pre, body, skipped] = elements(root).collect::<Vec<_>>()[..] else {
        panic!("IfThenElse with three children");
    };
    let grounded: Vec<_> = elements(pre).map(attrs).collect();
    assert_eq!(grounded[0]["x"], "{gripper}");
    assert_eq!(grounded[0]["name"], "isGrounded(gripper)");
    assert_eq!(body.tag_name().name(), "Parallel");
    assert_eq!(body.attribute("success_count"), Some("-1"));
    assert_eq!(body.attribute("failure_count"), Some("1"));
    assert_eq!(skipped.tag_name().name(), "AlwaysFailure");
    assert_eq!(skipped.attribute("_skipIf"), Some("true"));
    // Under the Selector a skipped skill must fail; under the Parallel it stays skipped.
    let base = tree_node(&doc, "base");
    assert_eq!(base.tag_name().name(), "ReactiveFallback");
    let kids: Vec<_> = elements(base).collect();
    assert_eq!(kids[0].tag_name().name(), "Fallback");
    let convert: Vec<_> = elements(kids[0]).collect();
    assert_eq!(convert[0].attribute("ID"), Some("done"));
    assert_eq!(convert[1].tag_name().name(), "AlwaysFailure");
    assert_eq!(
        kids[2].attribute("ID"),
        Some("align"),
        "align has no pre-conditions"
    );
    let behaviours: Vec<_> = elements(tree_node(&doc, "behaviours")).collect();
    assert!(behaviours.iter().all(|n| n.tag_name().name() == "SubTree"));
    // Serial* is BT.CPP's Sequence (it restarts after a failure, as ebt's does).
    let collision = tree_node(&doc, "check_collision");
    let serial = elements(collision).nth(1).unwrap();
    assert_eq!(serial.tag_name().name(), "Sequence");
    assert_eq!(serial.attribute("name"), Some("Serial*"));
    let kids: Vec<_> = elements(serial).map(attrs).collect();
    let [config, wait] = &kids[..] else {
        panic!("two children")
    };
    assert_eq!(config["x_off"], "0;0;0.2");
    assert_eq!(config["k_z"], "800");
    assert_eq!(config["c_F_z"], "0");
    assert_eq!(wait["duration"], "5");
    let shake = attrs(
        elements(elements(tree_node(&doc, "shake")).nth(1).unwrap())
            .next()
            .unwrap(),
    );
    assert_eq!(shake["phi_F_y"], (90f64.to_radians()).to_string());
    let force = attrs(
        elements(elements(tree_node(&doc, "shake")).next().unwrap())
            .next()
            .unwrap(),
    );
    assert_eq!(force["op"], ">");
    assert_eq!(force["name"], "property(> gripper[ForceNorm] 10 N)");
}

const TACTICS: &str = r#"
skill tactics {
    params { gripper: Gripper, hole: Cylinder, note: "say \"a<b\" & 'c'\n\tend" }
    processor: ParallelFf
    children { attempt(target: hole), attempt(target: hole, hold: 1 s), MotionCtrl }
}

skill attempt {
    params { target: Cylinder, hold: 2 s, offset: [0, 0, 20] cm }
    processor: RetryOnFail(Timeout(Serial*, 250 ms), 3)
    children { probe, seat(target: target), Wait(hold), Wait(0.5 s), ConfigMotion(x_off: offset, k: 300 N/m) }
}

skill probe {
    processor: NoFail(Selector*)
    children { touch, drift }
}

skill touch {
    params { gripper: Gripper }
    pre { property(> gripper[ForceNorm] 5 N) }
    children { ConfigMotion(c_F.z: -5 N) }
}

skill drift {
    params { gripper: Gripper, zone: Region("a&b") }
    processor: ParallelFs
    children { ConfigMotion(A_F.x: 1 N), Wait(1 s) }
}

primitive seat : Stop {
    params { gripper: Gripper, target: Cylinder }
    pre { not isType(target, Block)  hasProperty(target, Depth) }
    exec: ConfigMotion(x_g: target, stop: true)
    post { property(< gripper[Speed] 1 mm/s)  relation(target, contain, gripper) }
}
"#;

#[test]
fn decorators_primitives_values_and_bindings_map() {
    let dir = tempdir();
    let f = dir.join("tactics.skill");
    std::fs::write(&f, TACTICS).unwrap();
    let xml = export(&[f.to_str().unwrap()]);
    let doc = check(&xml);
    let par = initial_values(&doc);
    parallel_ff_and_bindings(par);
    decorators(&doc);
    nofail_and_parallel_fs(&doc);
    primitive(&doc);
    subtree_models(&doc);
}

/// The value keys start at their first declaration's literal, on the root's blackboard;
/// the string survives the escaping byte for byte. Returns the root's Parallel.
fn initial_values<'a, 'i>(doc: &'a Document<'i>) -> Node<'a, 'i> {
    let values = tree_node(doc, "tactics");
    assert_eq!(values.attribute("name"), Some("initial values"));
    let set: Vec<_> = named(values, "SetBlackboard")
        .into_iter()
        .map(attrs)
        .collect();
    let set: Vec<(&str, &str)> = set
        .iter()
        .map(|a| (a["output_key"].as_str(), a["value"].as_str()))
        .collect();
    assert_eq!(
        set,
        [
            ("note", "say \"a<b\" & 'c'\n\tend"),
            ("hold", "2"),
            ("offset", "0;0;0.2")
        ]
    );
    named(values, "Parallel")[0]
}

/// ParallelFf, shared skills, bindings to a key and to a literal.
fn parallel_ff_and_bindings(par: Node<'_, '_>) {
    assert_eq!(attrs(par)["success_count"], "-1");
    assert_eq!(attrs(par)["failure_count"], "1");
    let uses: Vec<_> = named(par, "SubTree").into_iter().map(attrs).collect();
    assert_eq!(uses[0]["target"], "{hole}");
    assert_eq!(uses[1]["hold"], "1");
    assert_eq!(
        (uses[0]["name"].as_str(), uses[1]["name"].as_str()),
        ("attempt.1", "attempt.2")
    );
}

/// RetryOnFail(Timeout(Serial*, 250 ms), 3): the decorators, outermost first.
fn decorators(doc: &Document<'_>) {
    let retry = tree_node(doc, "attempt");
    assert_eq!(retry.tag_name().name(), "RetryUntilSuccessful");
    assert_eq!(retry.attribute("num_attempts"), Some("3"));
    let timeout = elements(retry).next().unwrap();
    assert_eq!(
        (timeout.tag_name().name(), timeout.attribute("msec")),
        ("Timeout", Some("250"))
    );
    let serial = elements(timeout).next().unwrap();
    assert_eq!(serial.tag_name().name(), "Sequence");
    let kids: Vec<_> = elements(serial).collect();
    assert_eq!(kids[1].tag_name().name(), "Fallback", "seat can be skipped");
    let waits: Vec<_> = kids[2..4].iter().map(|n| attrs(*n)).collect();
    assert_eq!(
        (waits[0]["name"].as_str(), waits[0]["duration"].as_str()),
        ("Wait.1", "{hold}")
    );
    assert_eq!(
        (waits[1]["name"].as_str(), waits[1]["duration"].as_str()),
        ("Wait.2", "0.5")
    );
    let config = attrs(kids[4]);
    assert_eq!(
        (config["x_off"].as_str(), config["k"].as_str()),
        ("{offset}", "300;300;300")
    );
}

/// NoFail(Selector*), ParallelFs.
fn nofail_and_parallel_fs(doc: &Document<'_>) {
    let nofail = tree_node(doc, "probe");
    assert_eq!(nofail.tag_name().name(), "ForceSuccess");
    assert_eq!(
        elements(nofail).next().unwrap().tag_name().name(),
        "Fallback"
    );
    let fs = attrs(tree_node(doc, "drift"));
    assert_eq!(
        (fs["success_count"].as_str(), fs["failure_count"].as_str()),
        ("1", "1")
    );
}

/// The primitive: a negated and a plain pre-condition, the built-in, its post-conditions.
fn primitive(doc: &Document<'_>) {
    let seat = tree_node(doc, "seat");
    let [pre, post, _] = elements(seat).collect::<Vec<_>>()[..] else {
        panic!("IfThenElse")
    };
    let pre: Vec<_> = elements(pre).collect();
    assert_eq!(pre[0].tag_name().name(), "Inverter");
    assert_eq!(pre[0].attribute("name"), Some("not isType(target, Block)"));
    let is_type = attrs(elements(pre[0]).next().unwrap());
    assert_eq!(
        (is_type["x"].as_str(), is_type["type"].as_str()),
        ("{target}", "Block")
    );
    assert_eq!(attrs(pre[1])["property"], "Depth");
    assert_eq!(post.attribute("name"), Some("post"));
    let post: Vec<_> = elements(post).map(attrs).collect();
    assert_eq!(
        (post[0]["x_g"].as_str(), post[0]["stop"].as_str()),
        ("{target}", "true")
    );
    assert_eq!(
        (post[1]["op"].as_str(), post[1]["value"].as_str()),
        ("<", "0.001")
    );
    assert_eq!(post[2]["relation"], "contain");
}

/// The skills' parameters are their SubTree models' ports; a label survives the escaping.
fn subtree_models(doc: &Document<'_>) {
    let model = named(doc.root_element(), "TreeNodesModel")[0];
    let drift = elements(model)
        .find(|m| m.tag_name().name() == "SubTree" && m.attribute("ID") == Some("drift"))
        .unwrap();
    let docs: Vec<_> = elements(drift).filter_map(|p| p.text()).collect();
    assert_eq!(docs, ["an object: Gripper", "an object: Region(\"a&b\")"]);
}

#[test]
fn a_library_needs_a_skill_to_export() {
    let run = ebt(&["tree", "skills/motions.skill", "--format", "btcpp"]);
    assert_eq!(run.code, 2, "{}", run.stdout);
    assert!(run.stdout.is_empty());
}

#[test]
fn a_skill_named_as_a_btcpp_node_gets_a_tree_id_of_its_own() {
    // BT.CPP refuses a tree named as a registered node (`Sequence`, the custom
    // `Wait`) and, from 4.10, `root`; a trailing `_` keeps the IDs reversible.
    let dir = tempdir();
    let f = dir.join("reserved.skill");
    std::fs::write(
        &f,
        "skill root {\n    processor: Parallel\n    children { Sequence, hold_, MotionCtrl }\n}\n\n\
         skill Sequence { children { ConfigMotion(k.z: 0 N/m) } }\n\n\
         skill hold_ { children { Wait(1 s) } }\n",
    )
    .unwrap();
    let xml = export(&[f.to_str().unwrap()]);
    let doc = check(&xml);
    let root = doc.root_element();
    assert_eq!(root.attribute("main_tree_to_execute"), Some("root_"));
    let ids: Vec<_> = named(root, "BehaviorTree")
        .iter()
        .filter_map(|t| t.attribute("ID"))
        .collect();
    assert_eq!(ids, ["root_", "Sequence_", "hold__"]);
    let uses: Vec<_> = root
        .descendants()
        .filter(|n| n.has_tag_name("SubTree") && n.attribute("name").is_some())
        .map(|n| (n.attribute("ID").unwrap(), n.attribute("name").unwrap()))
        .collect();
    assert_eq!(uses, [("Sequence_", "Sequence"), ("hold__", "hold_")]);
}
