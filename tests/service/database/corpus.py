"""A small valid database and one malformed variant of it per rejection rule of the contract.

Each case is ``(name, old, new, expected)``: replace ``old`` by ``new`` in :data:`BASE`, and
the import must report ``expected``, a ``FILE:LINE: ...`` problem whose line is the first
line of the mutated text containing ``new``'s marker (``new``'s first line by default).
"""

from __future__ import annotations

from typing import NamedTuple

BASE = """\
format: baton-db/1
name: corpus
objects:
  - id: cyl
    shape: {type: cylinder, radius: 0.035, height: 0.2}
  - id: box
    shape: {type: box, size: [0.05, 0.05, 0.1]}
end_effectors:
  - id: table
    movable: false
    workspaces: [w1, w2]
  - id: shelf
    movable: false
    workspaces: [w2]
  - id: left
    movable: true
    workspaces: [w1, w2]
  - id: right
    movable: true
    workspaces: [w2]
workspaces:
  - id: w1
    adjacent: [w2]
    polygon: [[0.0, 0.0], [0.3, 0.0], [0.3, 0.3], [0.0, 0.3]]
    z: [0.0, 0.5]
  - id: w2
    polygon: [[0.3, 0.0], [0.6, 0.0], [0.6, 0.3], [0.3, 0.3]]
    z: [0.0, 0.5]
grasps:
  - id: g1
    object: cyl
    end_effector: table
    transitions: [g2]
    object_in_end_effector: {position: [0.0, 0.0, 0.1], quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}
  - id: g2
    object: cyl
    end_effector: left
    transitions: [g1, {to: g3, cost: 0.5}]
    quality: 0.9
    approach:
      - {position: [0.0, 0.0, 0.25], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
      - {position: [0.0, 0.0, 0.14], quaternion_wxyz: [0.0, 1.0, 0.0, 0.0]}
    hand: [0.0, 1.0]
  - id: g3
    object: cyl
    end_effector: right
    transitions: [g2, g4]
  - id: g4
    object: cyl
    end_effector: shelf
  - id: b1
    object: box
    end_effector: left
"""


class Case(NamedTuple):
    name: str
    old: str
    new: str
    expected: str
    """The problem text after ``FILE:LINE: `` (``{first}``: the line of ``first``)."""
    marker: str = ""
    """Text on the offending line (default: ``new``'s first line)."""
    first: str = ""


CASES: list[Case] = [
    Case(
        "unknown_top_level_key",
        "name: corpus\n",
        "name: corpus\ncolour: red\n",
        "colour: unknown key 'colour'; allowed keys: format, name, description, objects, "
        "end_effectors, workspaces, grasps",
        "colour: red",
    ),
    Case(
        "unknown_record_key",
        "    transitions: [g2, g4]\n",
        "    transitions: [g2, g4]\n    speed: 3\n",
        "record grasps[2] id=g3: speed: unknown key 'speed'; allowed keys: id, object, "
        "end_effector, name, transitions, quality, approach, object_in_end_effector, hand",
        "speed: 3",
    ),
    Case(
        "wrong_format",
        "format: baton-db/1",
        "format: baton-db/2",
        "format: Input should be 'baton-db/1' (got 'baton-db/2')",
    ),
    Case(
        "duplicate_id",
        "  - id: b1\n",
        "  - id: g2\n",
        "record grasps[4] id=g2: id: duplicate id 'g2' in grasps (first at index 1)",
    ),
    Case(
        "duplicate_yaml_key",
        "    end_effector: shelf\n",
        "    end_effector: shelf\n    end_effector: table\n",
        "record grasps[3] id=g4: duplicate key 'end_effector' (first at line {first}); "
        "a key may appear only once in a mapping",
        "end_effector: table",
        "end_effector: shelf",
    ),
    Case(
        "dangling_object",
        "  - id: b1\n    object: box\n",
        "  - id: b1\n    object: pot\n",
        "record grasps[4] id=b1: object: grasp 'b1' is for unknown object 'pot'; "
        "known objects: box, cyl",
        "object: pot",
    ),
    Case(
        "dangling_object_of_a_grasp_with_transitions",  # its transitions are not blamed too
        "  - id: g2\n    object: cyl\n",
        "  - id: g2\n    object: cil\n",
        "record grasps[1] id=g2: object: grasp 'g2' is for unknown object 'cil'; "
        "known objects: box, cyl",
        "object: cil",
    ),
    Case(
        "dangling_end_effector",
        "    object: box\n    end_effector: left\n",
        "    object: box\n    end_effector: elbow\n",
        "record grasps[4] id=b1: end_effector: grasp 'b1' is for unknown end-effector 'elbow'; "
        "known end-effectors: left, right, shelf, table",
        "end_effector: elbow",
    ),
    Case(
        "dangling_workspace_reach",
        "    movable: true\n    workspaces: [w2]\n",
        "    movable: true\n    workspaces: [w2, w9]\n",
        "record end_effectors[3] id=right: workspaces[1]: end-effector 'right' reaches "
        "unknown workspace 'w9'; known workspaces: w1, w2",
        "workspaces: [w2, w9]",
    ),
    Case(
        "dangling_workspace_adjacent",
        "    adjacent: [w2]\n",
        "    adjacent: [w2, w7]\n",
        "record workspaces[0] id=w1: adjacent[1]: workspace 'w1' is adjacent to unknown "
        "workspace 'w7'; known workspaces: w1, w2",
    ),
    Case(
        "dangling_grasp",
        "    transitions: [g2, g4]\n",
        "    transitions: [g2, g42]\n",
        "record grasps[2] id=g3: transitions[1]: grasp 'g3' has a transition to unknown "
        "grasp 'g42'; did you mean 'g4' or 'g2'? known grasps: b1, g1, g2, g3, g4",
    ),
    Case(
        "transition_between_objects",
        "    transitions: [g2, g4]\n",
        "    transitions: [g2, g4, b1]\n",
        "record grasps[2] id=g3: transitions[2]: transition 'g3' -> 'b1' joins grasps of "
        "different objects ('cyl' and 'box'); transitions stay within one object",
    ),
    Case(
        "transition_same_end_effector",
        "  - id: b1\n    object: box\n    end_effector: left\n",
        "  - id: b1\n    object: box\n    end_effector: left\n    transitions: [b2]\n"
        "  - id: b2\n    object: box\n    end_effector: left\n",
        "record grasps[4] id=b1: transitions[0]: transition 'b1' -> 'b2' stays within "
        "end-effector 'left'; a transition passes the object to another end-effector",
        "transitions: [b2]",
    ),
    Case(
        "transition_two_non_movable",
        "    end_effector: table\n    transitions: [g2]\n",
        "    end_effector: table\n    transitions: [g2, g4]\n",
        "record grasps[0] id=g1: transitions[1]: transition 'g1' -> 'g4' joins two non-movable "
        "end-effectors ('table', 'shelf'); surfaces cannot pass an object to each other",
        "transitions: [g2, g4]",
    ),
    Case(
        "non_finite_nan",
        "[0.0, 0.0, 0.1], quaternion_wxyz",
        "[0.0, .nan, 0.1], quaternion_wxyz",
        "record grasps[0] id=g1: object_in_end_effector.position[1]: number must be finite, "
        "got '.nan'",
    ),
    Case(
        "position_of_two_numbers",
        "[0.0, 0.0, 0.1], quaternion_wxyz",
        "[0.0, 0.1], quaternion_wxyz",
        "record grasps[0] id=g1: object_in_end_effector.position: has 2 value(s), value 3 is "
        "missing",
    ),
    Case(
        "unquoted_true_as_a_name",
        "name: corpus\n",
        "name: true\n",
        "name: Input should be a valid string (got True); YAML reads unquoted true/false as a "
        "boolean: quote it",
    ),
    Case(
        "yes_as_a_boolean",  # YAML 1.1 reads it as true; the contract reads YAML 1.2
        "  - id: left\n    movable: true\n",
        "  - id: left\n    movable: yes\n",
        "record end_effectors[2] id=left: movable: Input should be a valid boolean (got 'yes'); "
        "a boolean is true or false (YAML 1.2: yes, no, on and off are words)",
        marker="movable: yes",
    ),
    Case(
        "sexagesimal_cost",  # YAML 1.1 reads 1:30 as 90
        "{to: g3, cost: 0.5}",
        "{to: g3, cost: 1:30}",
        "record grasps[1] id=g2: transitions[1].cost: Input should be a valid number (got "
        "'1:30'); a number is written as in YAML 1.2 (1000, 1e3, 0.5, 0x1F; no _ or :)",
    ),
    Case(
        "underscored_cost",  # YAML 1.1 reads 1_0 as 10
        "{to: g3, cost: 0.5}",
        "{to: g3, cost: 1_0}",
        "record grasps[1] id=g2: transitions[1].cost: Input should be a valid number (got "
        "'1_0'); a number is written as in YAML 1.2 (1000, 1e3, 0.5, 0x1F; no _ or :)",
    ),
    Case(
        "tagged_string_cost",  # a tag is read as it says: !!str 0.5 is a quoted number
        "{to: g3, cost: 0.5}",
        "{to: g3, cost: !!str 0.5}",
        "record grasps[1] id=g2: transitions[1].cost: Input should be a valid number (got '0.5')",
    ),
    Case(
        "decimal_too_long",  # Python reads such a float, the contract refuses it alike
        "{to: g3, cost: 0.5}",
        "{to: g3, cost: 0." + "5" * 4400 + "}",
        "record grasps[1] id=g2: transitions[1].cost: invalid value: a number of 4,402 "
        "characters, longer than any field takes",
    ),
    Case(
        "derived_parameter_of_no_allowed_kind",
        "name: corpus\n",
        'name: corpus\nderived: {tool: t, version: "1", scene: s, seed: 0, '
        "parameters: {a: {nested: 1}}}\n",
        "derived.parameters.a: Input should be a valid number or a valid integer or a valid "
        "string or a valid boolean or a valid array",
        "derived:",
    ),
    Case(
        "boolean_as_number",
        "{to: g3, cost: 0.5}",
        "{to: g3, cost: true}",
        "record grasps[1] id=g2: transitions[1].cost: Input should be a valid number (got True)",
    ),
    Case(
        "quoted_number",
        "radius: 0.035",
        'radius: "0.035"',
        "record objects[0] id=cyl: shape.radius: Input should be a valid number (got '0.035')",
    ),
    Case(
        "word_as_boolean",
        "    movable: false\n    workspaces: [w2]\n",
        '    movable: "no"\n    workspaces: [w2]\n',
        "record end_effectors[1] id=shelf: movable: Input should be a valid boolean (got 'no')",
    ),
    Case(
        "number_as_boolean",
        "    movable: false\n    workspaces: [w2]\n",
        "    movable: 0\n    workspaces: [w2]\n",
        "record end_effectors[1] id=shelf: movable: Input should be a valid boolean (got 0)",
    ),
    Case(
        "non_finite_inf",
        "radius: 0.035",
        "radius: .inf",
        "record objects[0] id=cyl: shape.radius: number must be finite, got '.inf'",
    ),
    Case(
        "polygon_too_few_vertices",
        "    polygon: [[0.3, 0.0], [0.6, 0.0], [0.6, 0.3], [0.3, 0.3]]\n",
        "    polygon: [[0.3, 0.0], [0.6, 0.0]]\n",
        "record workspaces[1] id=w2: polygon: polygon needs at least 3 vertices, got 2",
    ),
    Case(
        "polygon_self_intersecting",
        "    polygon: [[0.3, 0.0], [0.6, 0.0], [0.6, 0.3], [0.3, 0.3]]\n",
        "    polygon: [[0.3, 0.0], [0.6, 0.3], [0.6, 0.0], [0.3, 0.3]]\n",
        "record workspaces[1] id=w2: polygon: polygon self-intersects (edges cross); "
        "give the vertices in order",
    ),
    Case(
        "z_min_above_z_max",
        "    polygon: [[0.3, 0.0], [0.6, 0.0], [0.6, 0.3], [0.3, 0.3]]\n    z: [0.0, 0.5]\n",
        "    polygon: [[0.3, 0.0], [0.6, 0.0], [0.6, 0.3], [0.3, 0.3]]\n    z: [0.6, 0.5]\n",
        "record workspaces[1] id=w2: z: z band [z_min, z_max] has z_min > z_max: [0.6, 0.5]",
        "z: [0.6, 0.5]",
    ),
    Case(
        "mesh_path_outside_folder",
        "    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        "    shape: {type: mesh, path: ../outside/pot.stl}\n",
        "record objects[1] id=box: shape.path: mesh path '../outside/pot.stl' must be relative "
        "to the YAML file's folder and never escape it",
    ),
    Case(
        "mesh_path_absolute",
        "    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        "    shape: {type: mesh, path: /etc/pot.stl}\n",
        "record objects[1] id=box: shape.path: mesh path '/etc/pot.stl' must be relative "
        "to the YAML file's folder and never escape it",
    ),
    Case(
        "mesh_file_missing",
        "    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        "    shape: {type: mesh, path: meshes/pot.stl}\n",
        "record objects[1] id=box: shape.path: mesh file 'meshes/pot.stl' does not exist (it "
        "is relative to the YAML file's folder)",
    ),
    Case(
        "mesh_path_up_and_out",
        "    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        "    shape: {type: mesh, path: meshes/../../pot.stl}\n",
        "record objects[1] id=box: shape.path: mesh path 'meshes/../../pot.stl' must be "
        "relative to the YAML file's folder and never escape it",
    ),
    Case(
        "mesh_path_empty",
        "    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        '    shape: {type: mesh, path: ""}\n',
        "record objects[1] id=box: shape.path: mesh path is empty; give the mesh file relative "
        "to the YAML file",
    ),
    Case(
        "zero_quaternion",
        "quaternion_wxyz: [1.0, 0.0, 0.0, 0.0]}",
        "quaternion_wxyz: [0.0, 0.0, 0.0, 0.0]}",
        "record grasps[0] id=g1: object_in_end_effector.quaternion_wxyz: quaternion must not "
        "be zero",
    ),
    Case(
        "empty_objects",
        "objects:\n  - id: cyl\n    shape: {type: cylinder, radius: 0.035, height: 0.2}\n"
        "  - id: box\n    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        "objects: []\n",
        "objects: List should have at least 1 item after validation, not 0",
    ),
    Case(
        "missing_required_key",
        "  - id: shelf\n    movable: false\n",
        "  - id: shelf\n",
        "record end_effectors[1] id=shelf: movable: missing required key 'movable'",
    ),
    Case(
        "bad_id",
        "  - id: b1\n",
        "  - id: 1b\n",
        "record grasps[4] id=1b: id: String should match pattern '^[A-Za-z][A-Za-z0-9_.-]{0,63}$' "
        "(got '1b')",
    ),
    Case(
        "id_too_long",
        "  - id: b1\n",
        "  - id: b" + "x" * 64 + "\n",
        "record grasps[4] id=b" + "x" * 64 + ": id: String should match pattern "
        "'^[A-Za-z][A-Za-z0-9_.-]{0,63}$' (got 'bxxxxxxxxxxxxxxxxxxx'..., 65 characters: an id "
        "has at most 64)",
    ),
    Case(
        "quality_out_of_range",
        "    quality: 0.9\n",
        "    quality: 1.5\n",
        "record grasps[1] id=g2: quality: Input should be less than or equal to 1 (got 1.5)",
    ),
    Case(
        "unknown_shape_type",
        "    shape: {type: box, size: [0.05, 0.05, 0.1]}\n",
        "    shape: {type: cone, size: [0.05, 0.05, 0.1]}\n",
        "record objects[1] id=box: shape: Input tag 'cone' found using 'type' does not match "
        "any of the expected tags: 'cylinder', 'box', 'sphere', 'mesh'",
    ),
    Case(
        "yaml_tag_not_allowed",
        "    adjacent: [w2]\n",
        "    adjacent: !!python/object:os.system [w2]\n",
        "record workspaces[0] id=w1: adjacent: YAML tag 'tag:yaml.org,2002:python/object:os.system' is "
        "not allowed; use plain mappings, lists, strings, numbers, booleans and null",
    ),
    Case(
        "yaml_timestamp_tag",  # YAML 1.1's timestamp is no YAML 1.2 core tag, written or not
        "name: corpus\n",
        "name: corpus\ndescription: !!timestamp 2024-05-01\n",
        "description: YAML tag 'tag:yaml.org,2002:timestamp' is not allowed; use plain mappings, "
        "lists, strings, numbers, booleans and null",
        "description:",
    ),
    Case(
        "duplicate_transition",
        "    transitions: [g2, g4]\n",
        "    transitions: [g2, g4, {to: g2, cost: 2}]\n",
        "record grasps[2] id=g3: transitions[2]: grasp 'g3' lists the transition to 'g2' "
        "twice: transitions[0] and transitions[2]",
    ),
    Case(
        "workspace_listed_twice",
        "  - id: left\n    movable: true\n    workspaces: [w1, w2]\n",
        "  - id: left\n    movable: true\n    workspaces: [w1, w2, w1]\n",
        "record end_effectors[2] id=left: workspaces[2]: end-effector 'left' lists workspace "
        "'w1' twice: workspaces[0] and workspaces[2]",
        "workspaces: [w1, w2, w1]",
    ),
    Case(
        "id_with_a_line_break",  # printed escaped: it must not forge a FILE:LINE: line
        "  - id: b1\n",
        '  - id: "b1\\n  base.yaml:1: fine"\n',
        "record grasps[4] id='b1\\n  base.yaml:1: fine': id: String should match pattern "
        "'^[A-Za-z][A-Za-z0-9_.-]{0,63}$' (got 'b1\\n  base.yaml:1: fine')",
    ),
    Case(
        "non_string_key",
        "    quality: 0.9\n",
        "    quality: 0.9\n    7: seven\n",
        "record grasps[1] id=g2: mapping keys must be strings, got '7'",
        "7: seven",
    ),
    Case(
        "not_a_mapping",
        BASE,
        "- just\n- a list\n",
        "the document must be a mapping, got a list",
    ),
    Case(
        "yaml_syntax_error",
        "    transitions: [g2, g4]\n",
        "    transitions: [g2, g4\n",
        "invalid YAML: did not find expected ',' or ']'",
        "- id: g4",  # where the parser notices
    ),
    Case(
        "wrong_indentation",  # a key one space too far out
        "    object: box\n    end_effector: left\n",
        "    object: box\n   end_effector: left\n",
        "invalid YAML: did not find expected '-' indicator; a list's items all start with "
        "'- ' at one indentation",
        "   end_effector: left",
    ),
    Case(  # a few lines of nested anchors expanding to 10^8 values: refused before validation
        "alias_bomb",
        "format: baton-db/1\n",
        "format: baton-db/1\nbomb:\n  a0: &a0 [x, x, x, x, x, x, x, x, x, x]\n"
        + "".join(f"  a{i}: &a{i} [{', '.join([f'*a{i - 1}'] * 10)}]\n" for i in range(1, 8)),
        "invalid YAML: its aliases expand to 123,457,008 values (238 written out), more than "
        "the 1,000,000 aliases may add: write the values out instead of nesting anchors",
        "format: baton-db/1",
    ),
    Case(  # past Python's 4300 digits of int(): a traceback before
        "integer_too_long",
        "cost: 0.5",
        "cost: " + "1" * 5000,
        "record grasps[1] id=g2: transitions[1].cost: invalid value: a number of 5,000 "
        "characters, longer than any field takes",
        "cost: 111",
    ),
    Case(  # a number past a float's range: it says so, and shows 40 characters of it
        "integer_past_a_float",
        "cost: 0.5",
        "cost: 1" + "0" * 400,
        "record grasps[1] id=g2: transitions[1].cost: Input should be a valid number (got "
        "1000000000000000000000000000000000000000... (401 characters)); it is too large for "
        "a number here (a float holds at most about 1.8e308)",
        "cost: 100",
    ),
    Case(  # the reader's own message named a position in "<unicode string>"
        "nul_character",
        "name: corpus",
        "name: cor\x00pus",
        "invalid YAML: character U+0000 is not allowed (control characters are not allowed)",
        "name: cor",
    ),
]


def mutate(case: Case) -> str:
    assert case.old in BASE, case.name
    return BASE.replace(case.old, case.new, 1)


def line_of(text: str, marker: str, start: int = 0) -> int:
    """1-based line of the first ``marker`` at or after character ``start``."""
    at = text.find(marker, start)
    assert at >= 0, f"marker {marker!r} not in text"
    return text.count("\n", 0, at) + 1


def expected_line(case: Case, text: str) -> int:
    start = BASE.index(case.old)  # the mutation starts here in both texts
    return line_of(text, case.marker or case.new.splitlines()[0].strip(), start)


def expected_problem(case: Case, text: str, file: str) -> str:
    expected = case.expected
    if case.first:
        expected = expected.replace("{first}", str(line_of(text, case.first)))
    return f"{file}:{expected_line(case, text)}: {expected}"
