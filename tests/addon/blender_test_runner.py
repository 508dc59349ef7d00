"""Run unittest test files inside Blender.

    blender -b --factory-startup --python-exit-code 1 \
        --python tests/addon/blender_test_runner.py -- tests/addon/test_compat.py [tests/addon/test_baking.py ...]

Loads each file as a module, runs all its TestCases, prints "N passed, M failed" alone on the last
line and exits with status 1 if anything failed, errored or could not be loaded (and 0 otherwise).
"""

import importlib.util
import os
import sys
import traceback
import unittest


def _test_files():
    args = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    return [os.path.abspath(a) for a in args]


def _load(path, number):
    directory = os.path.dirname(path)
    if directory not in sys.path:
        sys.path.insert(0, directory)
    name = f"blender_test_{number}_{os.path.splitext(os.path.basename(path))[0]}"
    spec = importlib.util.spec_from_file_location(name, path)
    module = importlib.util.module_from_spec(spec)
    sys.modules[name] = module
    spec.loader.exec_module(module)
    return module


class _ResultSayingWhyAtOnce(unittest.TextTestResult):
    """Prints a failure's or an error's traceback as soon as it happens, under its test's line, as well
    as in the summary at the end: a log cut short (CI keeps a part of a long one) still says why."""

    def addFailure(self, test, err):
        super().addFailure(test, err)
        self._say_why(test, err)

    def addError(self, test, err):
        super().addError(test, err)
        self._say_why(test, err)

    def _say_why(self, test, err):
        self.stream.writeln(self._exc_info_to_string(err, test))
        self.stream.flush()


def main():
    files = _test_files()
    if not files:
        print("usage: blender -b --python blender_test_runner.py -- TEST_FILE...", file=sys.stderr)
        print("0 passed, 1 failed")
        return 1
    suite = unittest.TestSuite()
    load_failures = 0
    for number, path in enumerate(files):
        try:
            suite.addTests(unittest.defaultTestLoader.loadTestsFromModule(_load(path, number)))
        except Exception:  # a file that does not load is a failure, reported, not a crash
            load_failures += 1
            print(f"could not load {path}:", file=sys.stderr)
            traceback.print_exc()
    result = unittest.TextTestRunner(stream=sys.stdout, verbosity=2, resultclass=_ResultSayingWhyAtOnce).run(suite)
    failed = len(result.failures) + len(result.errors) + len(result.unexpectedSuccesses) + load_failures
    passed = result.testsRun - len(result.failures) - len(result.errors) - len(result.skipped) \
        - len(result.unexpectedSuccesses)
    if result.skipped:
        print(f"({len(result.skipped)} skipped)")
    sys.stdout.flush()
    print(f"{passed} passed, {failed} failed")
    sys.stdout.flush()
    return 1 if failed or result.testsRun == 0 else 0


if __name__ == "__main__":
    code = main()
    # Blender ends the process with this status when a --python script raises SystemExit.
    sys.exit(code)
