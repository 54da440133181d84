"""Paths and the programs the report runs: drumdem, the test binaries, the repository's scripts."""
import json
import os
import subprocess
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


class Tools:
    def __init__(self, build_dir, runs_dir):
        self.build = os.path.abspath(build_dir)
        self.runs = os.path.abspath(runs_dir)
        self.drumdem = os.path.join(self.build, "src", "cli", "drumdem")

    def drumdem_json(self, *args):
        """`drumdem ARGS --json TMP` and the JSON it wrote; stdout is dropped, a failure raises."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out.json")
            subprocess.run([self.drumdem, *args, "--json", out], check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
            with open(out) as f:
                return json.load(f)

    def drumdem_json_any_exit(self, *args):
        """As drumdem_json, for commands that exit 2 when a check fails but still write their JSON."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "out.json")
            r = subprocess.run([self.drumdem, *args, "--json", out], cwd=ROOT, stdout=subprocess.DEVNULL,
                               stderr=subprocess.PIPE, text=True)
            if not os.path.exists(out):
                raise RuntimeError(f"drumdem {' '.join(args)} exited {r.returncode} without writing its JSON:\n"
                                   + r.stderr)
            with open(out) as f:
                return json.load(f)

    def test_figures(self, binary):
        """Per test name, the figures a GoogleTest binary records (tests/figures.hpp), as floats."""
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "gtest.json")
            subprocess.run([os.path.join(self.build, "tests", binary), f"--gtest_output=json:{out}"], check=True,
                           cwd=ROOT, stdout=subprocess.DEVNULL)
            with open(out) as f:
                report = json.load(f)
        standard = {"name", "file", "line", "status", "result", "timestamp", "time", "classname", "value_param",
                    "type_param", "failures"}
        figures = {}
        for suite in report["testsuites"]:
            for test in suite["testsuite"]:
                values = {k: float(v) for k, v in test.items() if k not in standard}
                if values:
                    figures[f"{suite['name']}.{test['name']}"] = values
        return figures

    def script(self, name, *args):
        """bash scripts/NAME ARGS with DRUMDEM set to this build's drumdem; its stdout."""
        env = dict(os.environ, DRUMDEM=self.drumdem)
        return subprocess.run(["bash", os.path.join(ROOT, "scripts", name), *args], check=True, cwd=ROOT, env=env,
                              stdout=subprocess.PIPE, text=True).stdout
