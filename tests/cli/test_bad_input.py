"""Bad input, one file per case: every case exits with the expected status, says what the
file's header expects, and writes nothing.

Each file under tests/data/bad/{model,table,polar,initial,inputs,avl,avl-mass}/ starts with a comment line

    # expect: STATUS "MESSAGE"

where MESSAGE must appear in stderr, with {file} standing for the file's path as passed
(so that file:line:column is checked). An optional `# run: ARGS` line replaces the default
command. Defaults: a model is flown (`simulate FILE -o OUT`); a table (an XFOIL polar) is
named by `file =` (`polar =`) of a small model written next to OUT and flown; an initial state is flown from (`simulate --initial
FILE -o OUT`); an inputs file is flown on cessna150-controls (`simulate cessna150-controls
--inputs FILE -o OUT`); an AVL geometry file is flown (`simulate FILE.avl -o OUT`), an AVL mass file
with a good geometry (`simulate tests/data/avl-models/rect-tail.avl --mass FILE -o OUT`).
Nothing may appear in OUT's folder and stdout must stay empty.
"""

import os
import pathlib
import re
import shlex
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
BIN = os.environ.get("AIRPLANE_BIN", str(ROOT / "build" / "airplane"))
BAD = ROOT / "tests" / "data" / "bad"

# A valid model around a table under test (the table's path is filled in).
TABLE_MODEL = """\
[[airfoil]]
name = "t"
file = "{table}"
[[mass]]
name = "a"
mass_kg = 100
position_m = [1, 0, 0.5]
[[mass]]
name = "b"
mass_kg = 100
position_m = [-1, 0.2, 0.5]
[[mass]]
name = "c"
mass_kg = 100
position_m = [0, -0.2, -0.5]
[[surface]]
name = "wing"
role = "wing"
root_m = [0, 0, 0]
span_m = 10
area_m2 = 15
"""

EXPECT = re.compile(r'^# expect: (\d+) "(.*)"$')
RUN = re.compile(r"^# run: (.*)$")


def header(path):
    """(status, message, run args or None) from the file's comment lines."""
    status = message = run = None
    for raw in path.read_bytes().splitlines()[:5]:
        line = raw.decode("utf-8", errors="replace")
        if m := EXPECT.match(line):
            status, message = int(m.group(1)), m.group(2).replace('\\"', '"')
        elif m := RUN.match(line):
            run = m.group(1)
    assert status is not None, f"{path} has no '# expect:' line"
    return status, message, run


def cases():
    for kind in ["model", "table", "polar", "initial", "inputs", "avl", "avl-mass"]:
        for path in sorted((BAD / kind).iterdir()):
            yield pytest.param(kind, path, id=f"{kind}/{path.name}")


def test_every_kind_has_cases():
    assert {p.values[0] for p in cases()} == {"model", "table", "polar", "initial", "inputs",
                                              "avl", "avl-mass"}
    assert len(list(cases())) >= 80


@pytest.mark.parametrize("kind,path", list(cases()))
def test_bad_input(kind, path, tmp_path):
    status, message, run = header(path)
    out_dir = tmp_path / "out"
    out_dir.mkdir()
    out = out_dir / "history.csv"
    fields = {"file": str(path), "out": str(out)}
    if kind in ("table", "polar"):
        model = tmp_path / "model.toml"
        text = TABLE_MODEL.format(table=path)
        if kind == "polar":
            text = text.replace('file = "', 'polar = "', 1)
        model.write_text(text)
        fields["model"] = str(model)
        default = "simulate {model} -o {out}"
    elif kind == "initial":
        default = "simulate --initial {file} -o {out}"
    elif kind == "inputs":
        default = "simulate cessna150-controls --inputs {file} -o {out}"
    elif kind == "avl-mass":
        fields["avl"] = str(ROOT / "tests" / "data" / "avl-models" / "rect-tail.avl")
        default = "simulate {avl} --mass {file} -o {out}"
    else:
        default = "simulate {file} -o {out}"
    args = [a.format(**fields) for a in shlex.split(run or default)]
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=120)
    expected = message.replace("{file}", str(path))
    assert p.returncode == status, p.stderr
    assert expected in p.stderr
    assert p.stderr.startswith("airplane: ")
    assert p.stdout == ""  # nothing written: no partial output, no summary
    assert list(out_dir.iterdir()) == []  # neither the output nor a temporary file


# Bad command-line values: (arguments, the message). {out} is an output file in an empty
# folder, {dir} that folder; every case must leave the folder empty.
OPTION_CASES = [
    (["simulate", "--dt", "0"], "--dt: expected a finite number > 0 s, found 0"),
    (["simulate", "--dt", "-0.01"], "--dt: expected a finite number > 0 s, found -0.01"),
    (["simulate", "--dt", "abc"], "--dt: expected a finite number > 0 s, found 'abc'"),
    (["simulate", "--dt", "nan"], "--dt: expected a finite number > 0 s, found nan"),
    (["simulate", "--dt", "inf"], "--dt: expected a finite number > 0 s, found inf"),
    (["simulate", "--dt", ""], "--dt: expected a finite number > 0 s, found ''"),
    (["simulate", "--duration", "-1"], "--duration: expected a finite number >= 0 s, found -1"),
    (["simulate", "--duration", "1e300"],
     "--duration: expected at most 1e12 steps of dt = 0.01 s, found 1e+302 steps"),
    (["simulate", "--integrator", "rk45"],
     "--integrator: expected one of euler, rk4, dopri5, found 'rk45'"),
    (["simulate", "--dihedral-deg", "95"],
     "--dihedral-deg: expected a number from -90 to 90 deg, found 95"),
    (["simulate", "--dihedral-deg", "-90.5"],
     "--dihedral-deg: expected a number from -90 to 90 deg, found -90.5"),
    (["simulate", "--dihedral-deg", "nan"],
     "--dihedral-deg: expected a number from -90 to 90 deg, found nan"),
    (["trim", "--dihedral-deg", "95"],
     "--dihedral-deg: expected a number from -90 to 90 deg, found 95"),
    (["simulate", "--every", "0"],
     "--every: expected a whole number from 1 to 1000000000000, found 0"),
    (["simulate", "--every", "1.5"],
     "--every: expected a whole number from 1 to 1000000000000, found 1.5"),
    (["simulate", "--every", "ten"],
     "--every: expected a whole number from 1 to 1000000000000, found 'ten'"),
    (["simulate", "--sideslip-deg", "100"],
     "--sideslip-deg: expected a number from -90 to 90 deg, found 100"),
    (["simulate", "--altitude-ft", "1e9"],
     "--altitude-ft: expected a number from -16404 to 262467 ft, found 1e9"),
    (["simulate", "--altitude-ft", "-100"],
     "--altitude-ft -100: expected a start the model can fly from, found one outside its "
     "envelope: the airframe reached the ground"),
    (["atmosphere", "--altitude-ft", "high"],
     "--altitude-ft: expected a number from -16404 to 262467 ft, found 'high'"),
    (["simulate", "--integrator", "dopri5", "--rtol", "0"],
     "--rtol: expected a finite number > 0, found 0"),
    (["simulate", "--atol", "-1e-9"], "--atol: expected a finite number > 0, found -1e-9"),
    (["simulate", "--initial", "{dir}/none.toml"], "--initial: File does not exist"),
    (["simulate", "--bogus"], "The following argument was not expected: --bogus"),
    (["info", "no-such-model"], "no such model file, and no bundled model of that name"),
    (["simulate", "--output", "{dir}/missing/x.csv"],
     "--output: {dir}/missing/x.csv: cannot write here: the folder '{dir}/missing' does not "
     "exist"),
    (["simulate", "-o", "{dir}"],
     "--output: {dir}: cannot write here: expected a file name, found a folder"),
]


@pytest.mark.parametrize("args,message", OPTION_CASES, ids=[" ".join(a) for a, _ in OPTION_CASES])
def test_bad_option(args, message, tmp_path):
    fields = {"dir": str(tmp_path), "out": str(tmp_path / "history.csv")}
    args = [a.format(**fields) for a in args]
    if args[0] == "simulate" and "-o" not in args and "--output" not in args:
        args += ["-o", fields["out"]]
    p = subprocess.run([BIN, *args], capture_output=True, text=True, timeout=120)
    assert p.returncode == 2, p.stderr
    assert p.stderr.startswith("airplane: error: ")
    assert message.format(**fields) in p.stderr
    assert p.stdout == ""
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("kind", ["model", "table", "initial"])
def test_a_file_of_zero_bytes(kind, tmp_path):
    empty = tmp_path / ("empty.csv" if kind == "table" else "empty.toml")
    empty.write_bytes(b"")
    out = tmp_path / "out" / "history.csv"
    out.parent.mkdir()
    if kind == "model":
        args, message = ["simulate", empty], f"{empty}: the file is empty: expected a model"
    elif kind == "table":
        model = tmp_path / "model.toml"
        model.write_text(TABLE_MODEL.format(table=empty))
        args, message = ["simulate", model], f"{empty}: the table is empty"
    else:
        args, message = (["simulate", "--initial", empty],
                         f"{empty}: the file is empty: expected an initial state")
    p = subprocess.run([BIN, *map(str, args), "-o", out], capture_output=True, text=True,
                       timeout=120)
    assert p.returncode == 2 and message in p.stderr, p.stderr
    assert p.stdout == "" and list(out.parent.iterdir()) == []
