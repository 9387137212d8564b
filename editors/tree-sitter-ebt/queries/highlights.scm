; Highlights for ebt skill files. Capture names are the tree-sitter CLI's
; standard ones, which Neovim and Helix themes also know. No two patterns
; capture the same node with different names, so the order of the patterns
; does not matter (editors disagree on which of two matches wins).

(comment) @comment

; Keywords
[
  "use"
  "skill"
  "primitive"
  "params"
  "pre"
  "post"
  "processor"
  "children"
  "exec"
] @keyword

(library_declaration) @keyword

(negation) @keyword

; Declarations: `skill NAME : TYPE`
(name) @function

(skill_type) @type

; Parameters: `gripper: Gripper`, `bore: Cylinder("cylinder_2")`
(param_name) @variable.parameter

(type_name) @type

; Conditions: `relation(target, dx, gripper)`, `property(> gripper[ForceNorm] 10 N)`
(condition
  name: (identifier) @function.builtin)

; Allen's relations on an axis (`dx`, `piy`, `eqz`) and the scene graph's edges.
(condition
  name: (identifier) @_relation
  arguments: (condition_arguments
    (identifier) @constant.builtin)
  (#eq? @_relation "relation")
  (#any-of? @constant.builtin
    "px" "py" "pz" "pix" "piy" "piz" "mx" "my" "mz"
    "mix" "miy" "miz" "ox" "oy" "oz" "oix" "oiy" "oiz"
    "sx" "sy" "sz" "six" "siy" "siz" "dx" "dy" "dz"
    "dix" "diy" "diz" "fx" "fy" "fz" "fix" "fiy" "fiz"
    "eqx" "eqy" "eqz" "contain" "hasA"))

(access
  object: (identifier) @variable
  property: (property) @property)

(condition
  name: (identifier) @_condition
  arguments: (condition_arguments
    (identifier) @variable)
  (#not-eq? @_condition "relation"))

(condition
  name: (identifier) @_relation
  arguments: (condition_arguments
    (identifier) @variable)
  (#eq? @_relation "relation")
  (#not-any-of? @variable
    "px" "py" "pz" "pix" "piy" "piz" "mx" "my" "mz"
    "mix" "miy" "miz" "ox" "oy" "oz" "oix" "oiy" "oiz"
    "sx" "sy" "sz" "six" "siy" "siz" "dx" "dy" "dz"
    "dix" "diy" "diz" "fx" "fy" "fz" "fix" "fiy" "fiz"
    "eqx" "eqy" "eqz" "contain" "hasA"))

(comparator) @operator

; Processors: `Serial*`, `->*`, `RetryOnFail(Serial*, 3)`
(processor_name) @function.builtin

; Children and exec: `ConfigMotion(k.z: 0 N/m)`
((call
  name: (identifier) @function.builtin)
  (#any-of? @function.builtin "ConfigMotion" "MotionCtrl" "Wait"))

((call
  name: (identifier) @function)
  (#not-any-of? @function "ConfigMotion" "MotionCtrl" "Wait"))

(arg_name
  parameter: (identifier) @variable.parameter)

(axis) @property

(arg
  value: (identifier) @variable)

; Literals
(number) @number

(non_finite) @number

(unit) @type.builtin

(string) @string

(escape_sequence) @string.escape

(boolean) @constant.builtin

; Punctuation
[
  "{"
  "}"
  "("
  ")"
  "["
  "]"
] @punctuation.bracket

[
  ","
  ":"
  "."
] @punctuation.delimiter
