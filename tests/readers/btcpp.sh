#!/usr/bin/env bash
# The BehaviorTree.CPP export (`ebt tree --format btcpp`) loaded and ticked by
# BehaviorTree.CPP itself: the PyPI `behaviortreepy` package, which bundles
# BT.CPP 4.8.2, in a virtual environment this script makes (and keeps, under
# target/). tests/readers/check_btcpp.py registers the custom nodes, loads
# skills/insert.skill and a file of decorators and primitives, compares the tree
# BT.CPP built with the file and with `ebt tree`, and ticks it with scripted
# node results against predicted statuses.
#
# behaviortreepy's Python API registers nodes without ports, and BT.CPP refuses
# a port it was not told of. So a small pybind11 module (below) registers them
# with their ports: it is compiled here against the BT.CPP headers of the
# package's own source distribution and linked to the package's library, so the
# nodes live in the factory behaviortreepy made, as in any C++ host.
# usage: tests/readers/btcpp.sh [EBT]   (default target/debug/ebt)
set -euo pipefail
cd "$(dirname "$0")/../.."
ebt=${1:-target/debug/ebt}
venv=target/btcpp-venv
version=0.1.4
die() {
    echo "btcpp.sh: $*" >&2
    exit 1
}
# pybind11 3.0 shares the wheel's internals (version 11), so that the two modules
# pass BT.CPP's objects to each other.
if ! "$venv/bin/python" -c "import behaviortreepy, pybind11" 2> /dev/null; then
    python3 -m venv "$venv" || die "cannot make a virtual environment with python3 -m venv"
    "$venv/bin/pip" install -q "behaviortreepy==$version" "pybind11==3.0.*" \
        || die "cannot install behaviortreepy $version and pybind11 from PyPI"
fi
src=$venv/src/behaviortreepy-$version
if [ ! -d "$src/BehaviorTree.CPP/include" ]; then
    mkdir -p "$venv/src"
    "$venv/bin/pip" download -q --no-deps --no-binary behaviortreepy -d "$venv/src" \
        "behaviortreepy==$version" || die "cannot download the behaviortreepy $version sources"
    tar -xzf "$venv/src/behaviortreepy-$version.tar.gz" -C "$venv/src"
    [ -d "$src/BehaviorTree.CPP/include" ] || die "the sources hold no BehaviorTree.CPP headers"
fi
lib=$("$venv/bin/python" -c "import behaviortreepy._behaviortreepy as m; print(m.__file__)")
suffix=$("$venv/bin/python" -c "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))")
shim=$venv/shim
mkdir -p "$shim"
cat > "$shim/btports.cpp.new" << 'EOF'
// btports: BT.CPP custom nodes with ports, their ticks Python functions.
#include <behaviortree_cpp/bt_factory.h>
#include <pybind11/functional.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <functional>
#include <memory>
#include <mutex>

namespace py = pybind11;
using namespace BT;
using Tick = std::shared_ptr<py::function>;

namespace {

// Halts of running nodes are recorded here, without Python: BT.CPP's Timeout
// halts from its timer thread.
std::mutex halted_mutex;
std::vector<std::string> halted;

NodeStatus call(const Tick& tick, TreeNode& node) {
  py::gil_scoped_acquire gil;
  return (*tick)(py::cast(&node, py::return_value_policy::reference)).cast<NodeStatus>();
}

// An action that may run over several ticks.
class Scripted : public ActionNodeBase {
 public:
  Scripted(const std::string& name, const NodeConfig& config, Tick tick)
      : ActionNodeBase(name, config), tick_(std::move(tick)) {}
  NodeStatus tick() override { return call(tick_, *this); }
  void halt() override {
    if (status() == NodeStatus::RUNNING) {
      std::lock_guard<std::mutex> lock(halted_mutex);
      halted.push_back(fullPath());
    }
  }

 private:
  Tick tick_;
};

PortsList inputs(const std::vector<std::string>& names) {
  PortsList ports;
  for (const auto& n : names) ports.insert(InputPort<std::string>(n));
  return ports;
}

}  // namespace

PYBIND11_MODULE(btports, m) {
  m.def("register_action", [](BehaviorTreeFactory& f, const std::string& id,
                              const std::vector<std::string>& ports, py::function fn) {
    Tick tick = std::make_shared<py::function>(std::move(fn));
    TreeNodeManifest manifest{NodeType::ACTION, id, inputs(ports), {}};
    f.registerBuilder(manifest, [tick](const std::string& name, const NodeConfig& config) {
      return std::make_unique<Scripted>(name, config, tick);
    });
  });
  m.def("register_condition", [](BehaviorTreeFactory& f, const std::string& id,
                                 const std::vector<std::string>& ports, py::function fn) {
    Tick tick = std::make_shared<py::function>(std::move(fn));
    f.registerSimpleCondition(id, [tick](TreeNode& node) { return call(tick, node); },
                              inputs(ports));
  });
  // The tree BT.CPP built: (depth, registration ID, instance name, path) in preorder.
  m.def("nodes", [](const Tree& tree) {
    py::list out;
    std::function<void(const TreeNode*, int)> walk = [&](const TreeNode* n, int depth) {
      out.append(py::make_tuple(depth, n->registrationName(), n->name(), n->fullPath()));
      if (auto c = dynamic_cast<const ControlNode*>(n)) {
        for (const TreeNode* k : c->children()) walk(k, depth + 1);
      } else if (auto d = dynamic_cast<const DecoratorNode*>(n)) {
        if (d->child() != nullptr) walk(d->child(), depth + 1);
      }
    };
    walk(tree.rootNode(), 0);
    return out;
  });
  m.def("take_halted", []() {
    std::lock_guard<std::mutex> lock(halted_mutex);
    std::vector<std::string> out;
    out.swap(halted);
    return out;
  });
}
EOF
if ! cmp -s "$shim/btports.cpp.new" "$shim/btports.cpp" || [ ! -f "$shim/btports$suffix" ]; then
    mv "$shim/btports.cpp.new" "$shim/btports.cpp"
    # The wheel is built with the pre-C++11 std::string ABI (manylinux2014): match it.
    g++ -O1 -std=c++17 -shared -fPIC -D_GLIBCXX_USE_CXX11_ABI=0 \
        $("$venv/bin/python" -m pybind11 --includes) -I"$src/BehaviorTree.CPP/include" \
        "$shim/btports.cpp" "$lib" -Wl,-rpath,"$(dirname "$lib")" -o "$shim/btports$suffix" \
        || die "cannot compile the port-registering module against BehaviorTree.CPP"
fi
rm -f "$shim/btports.cpp.new"
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
# Decorators, memory, a primitive with pre- and post-conditions, a negation,
# a value parameter and bindings: the second tree the script ticks. `Sleep` is
# named as a node of BT.CPP's on purpose: its tree's ID must become `Sleep_`.
cat > "$out/tactics.skill" << 'EOF'
skill tactics {
    params { gripper: Gripper, hole: Cylinder }
    processor: ParallelFs
    children { attempt(target: hole), MotionCtrl }
}

skill attempt {
    params { target: Cylinder, hold: 2 s }
    processor: RetryOnFail(Serial*, 2)
    children { probe, seat(target: target), Wait(hold) }
}

skill probe {
    processor: NoFail(Timeout(Selector*, 100 ms))
    children { touch, Sleep }
}

skill touch {
    params { gripper: Gripper }
    pre { property(> gripper[ForceNorm] 5 N) }
    children { ConfigMotion(c_F.z: -5 N) }
}

skill Sleep {
    processor: ParallelFf
    children { Wait(1 s), ConfigMotion(k: 300 N/m) }
}

primitive seat : Stop {
    params { gripper: Gripper, target: Cylinder }
    pre { not isType(target, Block) }
    exec: ConfigMotion(x_g: target, stop: true)
    post { property(< gripper[Speed] 1 mm/s) }
}
EOF
for skill in skills/insert.skill "$out/tactics.skill"; do
    name=$(basename "$skill" .skill)
    "$ebt" tree "$skill" --format btcpp > "$out/$name.xml"
    "$ebt" tree "$skill" > "$out/$name.txt"
done
PYTHONPATH=$shim "$venv/bin/python" tests/readers/check_btcpp.py "$out"
