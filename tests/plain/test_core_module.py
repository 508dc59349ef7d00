"""The compiled core `_core` under plain Python, without Blender: it loads the way the add-on loads it
(core.diagnose on its folder, the ABI checked), works on a real song, and its stub
addon/dance_evolution/_core.pyi says what the module holds: every public name of the module is in the
stub and every name of the stub in the module, each function's and method's parameters named and
defaulted alike wherever pybind11 writes a signature (the first line of its docstring).

DANCEVO_CORE (set by CTest) is the built module, $<TARGET_FILE:_core>.
"""

import ast
import json
import os
import re
import unittest

import numpy as np

import plain

CORE_FILE = os.environ.get("DANCEVO_CORE", "")
STUB = os.path.join(plain.ADDON_SOURCE, "_core.pyi")
DEMO_SONG = os.path.join(plain.REPOSITORY, "samples", "demo_dnb.wav")
PYBIND_PROPERTY_NAMES = {"name", "value"}  # what pybind11 adds to every enum


def load_core():
    import core  # addon/dance_evolution/core.py: no bpy at import (the problem panel imports it late)
    module, problem = core.diagnose(os.path.dirname(CORE_FILE))
    if module is None:
        raise AssertionError(problem)
    return module


def split_parameters(text):
    """'a: int, b: list[int] = [1, 2]' -> ['a: int', 'b: list[int] = [1, 2]'] (commas inside brackets kept)."""
    parts, depth, current = [], 0, ""
    for char in text:
        depth += char in "([{<"
        depth -= char in ")]}>"
        if char == "," and depth == 0:
            parts.append(current.strip())
            current = ""
        else:
            current += char
    return parts + ([current.strip()] if current.strip() else [])


def pybind_parameters(function, name):
    """[(parameter, has a default)] from pybind11's signature line, without self; None if it has none
    (an overloaded function) or names its parameters arg0, arg1... (no py::arg: nothing to compare)."""
    first = (getattr(function, "__doc__", None) or "").splitlines()
    match = re.match(rf"^{re.escape(name)}\((.*)\)( -> .*)?$", first[0]) if first else None
    if match is None or "*args" in match.group(1):
        return None
    parameters = [(part.split(":")[0].split("=")[0].strip(), "=" in part) for part in split_parameters(match.group(1))]
    parameters = [p for p in parameters if p[0] != "self"]
    if any(re.fullmatch(r"arg\d+", p) for p, _default in parameters):
        return None
    return parameters


def stub_parameters(node):
    arguments = node.args
    names = [a.arg for a in arguments.posonlyargs + arguments.args]
    defaults = [False] * (len(names) - len(arguments.defaults)) + [True] * len(arguments.defaults)
    names += [a.arg for a in arguments.kwonlyargs]
    defaults += [d is not None for d in arguments.kw_defaults]
    return [(n, d) for n, d in zip(names, defaults) if n not in ("self", "cls")]


def stub_members(body):
    """{name: FunctionDef or None (an attribute)} of a module or class body, public names only."""
    members = {}
    for node in body:
        if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)):
            members[node.name] = node
        elif isinstance(node, ast.AnnAssign) and isinstance(node.target, ast.Name):
            members[node.target.id] = None
        elif isinstance(node, ast.ClassDef):
            members[node.name] = node
    return {name: node for name, node in members.items() if not name.startswith("_") or name == "__version__"}


@unittest.skipUnless(CORE_FILE, "DANCEVO_CORE is not set (run through CTest)")
class CoreModuleTests(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.core = load_core()

    def test_it_hears_a_song_and_dances_to_it(self):
        _core = self.core
        song = _core.listen(DEMO_SONG, _core.hearing_preset("musical"))
        self.assertEqual((song.kind, song.inputs.dtype, song.inputs.shape[1]), ("audio", np.float32, 16))
        self.assertTrue(0.0 <= song.inputs.min() and song.inputs.max() <= 1.0)
        population = _core.Population.new_random(7)
        channels = len(json.loads(_core.channel_map_json())["channels"])
        degrees = _core.Choreographer().perform(population, song, 24.0)
        self.assertEqual(degrees.shape, (5, _core.Choreographer().frames(song, 24.0), channels))
        again = _core.Population.from_json(population.to_json())
        np.testing.assert_array_equal(_core.Choreographer().perform(again, song, 24.0), degrees)

    def test_parts_mutations_and_grafts_change_only_those_parts(self):
        _core = self.core
        song = _core.listen(DEMO_SONG, _core.hearing_preset("musical"))
        population = _core.Population.new_random(11)
        before = _core.Choreographer().perform(population, song, 24.0)
        population.mutate(1, power=1.0, parts="arms")
        mutated = _core.Choreographer().perform(population, song, 24.0)
        arms = list(range(12, 24))
        self.assertEqual(_core.part_channels("arms"), arms)
        self.assertEqual(_core.part_names(arms), "arms")
        with self.assertRaises(ValueError):
            _core.part_channels("wings")
        lineage = population.lineage()
        self.assertEqual([g["breeding"] for g in lineage], ["random", "mutation"])
        self.assertEqual((lineage[1]["parent"], lineage[1]["pick"], lineage[1]["parts"]), (0, 1, "arms"))
        self.assertEqual(lineage[1]["outputs"], arms)
        self.assertEqual(lineage[0]["children"], [1])
        others = [c for c in range(before.shape[2]) if c not in arms]
        np.testing.assert_array_equal(mutated[:, :, others], np.repeat(before[1:2, :, others], 5, axis=0))
        self.assertFalse(np.array_equal(mutated[0, :, arms], before[1, :, arms]))
        population.graft(3, "legs")
        grafted = _core.Choreographer().perform(population, song, 24.0)
        legs = list(range(24, 34))
        np.testing.assert_array_equal(grafted[0, :, legs], mutated[3, :, legs])
        np.testing.assert_array_equal(grafted[0, :, :24], mutated[0, :, :24])
        self.assertEqual(population.lineage()[2]["parts"], "legs")
        with self.assertRaises(ValueError):
            population.graft(0, "wings")

    def test_bad_input_is_an_input_error_naming_the_file(self):
        missing = os.path.join(plain.REPOSITORY, "no such song.wav")
        with self.assertRaises(self.core.InputError) as raised:
            self.core.listen(missing)
        self.assertIsInstance(raised.exception, ValueError)
        self.assertEqual((raised.exception.file, raised.exception.problem), (missing, "no such file"))

    def test_the_stub_holds_exactly_the_modules_public_names(self):
        with open(STUB, encoding="utf-8") as handle:
            stub = stub_members(ast.parse(handle.read(), STUB).body)
        module = {name for name in dir(self.core) if not name.startswith("_") or name == "__version__"}
        self.assertEqual(sorted(module - set(stub)), [], "in _core but not in _core.pyi")
        self.assertEqual(sorted(set(stub) - module), [], "in _core.pyi but not in _core")

    def test_every_class_and_signature_matches_the_stub(self):
        with open(STUB, encoding="utf-8") as handle:
            stub = stub_members(ast.parse(handle.read(), STUB).body)
        problems = []
        for name, node in stub.items():
            value = getattr(self.core, name, None)
            if isinstance(node, ast.ClassDef):
                problems += self.class_problems(name, value, stub_members(node.body))
            elif isinstance(node, ast.FunctionDef):
                problems += self.signature_problems(name, value, node)
        self.assertEqual(problems, [], "\n".join(problems))

    def class_problems(self, name, cls, stubbed):
        own = {n for n in vars(cls) if not n.startswith("_")}
        if hasattr(cls, "__members__"):  # an enum: its members, not pybind11's name/value
            own -= PYBIND_PROPERTY_NAMES
        if issubclass(cls, BaseException):  # InputError's file and problem are set on each instance
            own |= {n for n in vars(self.raised(cls)) if not n.startswith("_")}
        problems = [f"{name}.{n}: in _core, not in the stub" for n in sorted(own - set(stubbed))]
        problems += [f"{name}.{n}: in the stub, not in _core" for n in sorted(set(stubbed) - own)]
        for member, node in stubbed.items():
            if isinstance(node, ast.FunctionDef) and member in own:
                problems += self.signature_problems(f"{name}.{member}", getattr(cls, member), node)
        return problems

    def raised(self, error_type):
        """An instance of `error_type` as the core raises it (from a song that does not exist)."""
        with self.assertRaises(error_type) as raised:
            self.core.listen(os.path.join(plain.REPOSITORY, "no such song.wav"))
        return raised.exception

    @staticmethod
    def signature_problems(name, function, node):
        compiled = pybind_parameters(function, name.rsplit(".", 1)[-1])
        if compiled is None:
            return []
        stubbed = stub_parameters(node)
        if compiled == stubbed:
            return []
        return [f"{name}: _core takes {compiled}, the stub says {stubbed}"]


class SignatureReadingTests(unittest.TestCase):
    """The reading of pybind11's signatures, on lines as pybind11 2.10 writes them."""

    def test_parameters_defaults_and_self(self):
        class Fake:
            __doc__ = ("retarget(self: dancevo.X, bone_map_json: str, rests: numpy.ndarray[numpy.float64], "
                       "facing_degrees: float = 0.0, names: List[str] = [], pair: Tuple[int, int] = (1, 2)) -> None")
        self.assertEqual(pybind_parameters(Fake, "retarget"),
                         [("bone_map_json", False), ("rests", False), ("facing_degrees", True), ("names", True),
                          ("pair", True)])

    def test_unnamed_and_overloaded_functions_are_not_compared(self):
        class Unnamed:
            __doc__ = "encode_png(arg0: numpy.ndarray) -> bytes"

        class Overloaded:
            __doc__ = "frames(*args, **kwargs)\nOverloaded function."
        self.assertIsNone(pybind_parameters(Unnamed, "encode_png"))
        self.assertIsNone(pybind_parameters(Overloaded, "frames"))


if __name__ == "__main__":
    unittest.main()
