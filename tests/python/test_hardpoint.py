"""The hardpoint Python module against the hardpoint command line (CTest python_module).
Needs HARDPOINT_BINARY_DIR and HARDPOINT_SOURCE_DIR, and PYTHONPATH=<build>/python."""
import csv
import json
import os
import shutil
import subprocess
import tempfile
import unittest

import numpy as np

import hardpoint

BUILD = os.environ["HARDPOINT_BINARY_DIR"]
SOURCE = os.environ["HARDPOINT_SOURCE_DIR"]
CLI = os.path.join(BUILD, "hardpoint")
GT3 = os.path.join(SOURCE, "examples", "gt3", "gt3.yaml")
RUN01 = os.path.join(SOURCE, "examples", "parametric", "run01.yaml")


def cli(*args):
    return subprocess.run([CLI, *args], capture_output=True, text=True)


def read_csv(path):
    """The CLI's CSV as (header, rows of floats)."""
    with open(path, newline="") as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    return rows[0], np.array(rows[1:], dtype=float)


def cli_error(*args):
    """The message the CLI prints for bad input (after 'error: '), and its exit status."""
    done = cli(*args)
    lines = [l for l in done.stderr.splitlines() if l.startswith("error: ")]
    return lines[0][len("error: "):] if lines else done.stderr, done.returncode


class Scratch(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="hp_python_")
        self.addCleanup(shutil.rmtree, self.dir)


class Sweeps(Scratch):
    def test_heave_with_steer_held_equals_the_cli_csv(self):
        path = os.path.join(self.dir, "heave.csv")
        done = cli("simulate", GT3, "--motion", "heave", "--range", "-50:50:5", "--motion", "steer=90", "--csv", path)
        self.assertEqual(done.returncode, 0, done.stderr)
        header, values = read_csv(path)
        r = hardpoint.Model.load(GT3).simulate("heave", -50, 50, 5, hold={"steer": 90})
        self.assertTrue(r.complete)
        self.assertEqual(r.columns, header)
        # The CSV prints 10 significant digits.
        for c, name in enumerate(header):
            np.testing.assert_allclose(r[name], values[:, c], rtol=1e-9, atol=1e-9, err_msg=name)

    def test_roll_and_pitch_axes_equal_the_cli(self):
        m = hardpoint.Model.load(GT3)
        for motion, option, axis, text in [
                ("roll", "--roll-axis", "instant", "instant"),
                ("pitch", "--pitch-axis", "instant", "instant"),
                ("roll", "--roll-axis", ((0, 0, 300), (1, 0, 0.1)), "0,0,300,1,0,0.1")]:
            path = os.path.join(self.dir, motion + ".csv")
            done = cli("simulate", GT3, "--motion", motion, "--range", "-1:1:0.5", option, text, "--csv", path)
            self.assertEqual(done.returncode, 0, done.stderr)
            header, values = read_csv(path)
            r = m.simulate(motion, -1, 1, 0.5, **{motion + "_axis": axis})
            self.assertEqual(r.columns, header)
            for c, name in enumerate(header):
                np.testing.assert_allclose(r[name], values[:, c], rtol=1e-9, atol=1e-9, err_msg=f"{text} {name}")
        # The instantaneous axis is not the default one.
        self.assertGreater(np.max(np.abs(m.simulate("roll", -1, 1, 0.5, roll_axis="instant")["camber_fl"]
                                         - m.simulate("roll", -1, 1, 0.5)["camber_fl"])), 1e-6)

    def test_shapes_and_units(self):
        r = hardpoint.Model.load(GT3).simulate("roll", -1.5, 1.5, 0.25)
        self.assertEqual(len(r), 13)  # -1.5 .. 1.5 by 0.25
        self.assertEqual(r.columns[0], "roll_deg")
        np.testing.assert_allclose(r["roll_deg"], np.linspace(-1.5, 1.5, 13), atol=1e-12)
        for name in r.columns:
            self.assertEqual(r[name].shape, (13,), name)
            self.assertEqual(r[name].dtype, np.float64, name)
        self.assertEqual(r.units["camber_fl"], "deg")
        self.assertEqual(r.units["scrub_radius_fl"], "mm")
        self.assertEqual(r.units["roll_deg"], "deg")
        self.assertEqual(set(r.to_dict()), set(r.columns))

    def test_check_is_the_static_step_of_a_sweep(self):
        m = hardpoint.Model.load(GT3)
        static = m.check()
        r = m.simulate("heave", -10, 10, 5)
        zero = list(r["heave_mm"]).index(0.0)
        self.assertIn("camber_fl", static)
        self.assertNotIn("heave_mm", static)
        for name, value in static.items():
            self.assertAlmostEqual(r[name][zero], value, places=9, msg=name)

    def test_to_pandas_when_pandas_is_there(self):
        try:
            import pandas  # noqa: F401
        except ImportError:
            self.skipTest("pandas is not installed")
        frame = hardpoint.Model.load(GT3).simulate("heave", -5, 5, 5).to_pandas()
        self.assertEqual(list(frame.columns)[0], "heave_mm")


class Points(Scratch):
    def test_moving_a_tie_rod_point_equals_the_cli_on_the_saved_model(self):
        m = hardpoint.Model.load(GT3)
        points = m.points
        x, y, z = points["CHAS_TiePnt_front"]
        before = m.simulate("heave", -20, 20, 10)["toe_fl"]
        m.points = {"CHAS_TiePnt_front": (x, y, z + 5)}
        self.assertEqual(m.points["CHAS_TiePnt_front"], (x, y, z + 5))
        self.assertEqual(m.points["UPRI_TiePnt_front"], points["UPRI_TiePnt_front"])
        after = m.simulate("heave", -20, 20, 10)
        self.assertGreater(np.max(np.abs(after["toe_fl"] - before)), 1e-3)  # bump steer changed
        saved = os.path.join(self.dir, "moved.yaml")
        m.save(saved)
        path = os.path.join(self.dir, "moved.csv")
        self.assertEqual(cli("simulate", saved, "--motion", "heave", "--range", "-20:20:10", "--csv", path).returncode, 0)
        header, values = read_csv(path)
        for c, name in enumerate(header):
            np.testing.assert_allclose(after[name], values[:, c], rtol=1e-9, atol=1e-9, err_msg=name)

    def test_bad_point_keys_and_values_raise(self):
        m = hardpoint.Model.load(GT3)
        with self.assertRaises(KeyError):
            m.points = {"CHAS_Nowhere_front": (0, 0, 0)}
        with self.assertRaises(ValueError):
            m.points = {"CHAS_TiePnt_front": (0, 0)}


class Errors(Scratch):
    def test_missing_model_file_raises_the_cli_message(self):
        missing = os.path.join(self.dir, "missing.yaml")
        message, status = cli_error("check", missing)
        self.assertEqual(status, 3)  # the CLI's I/O failure is Python's OSError
        with self.assertRaises(hardpoint.IoError) as e:
            hardpoint.Model.load(missing)
        self.assertIsInstance(e.exception, OSError)
        self.assertEqual(str(e.exception), message)

    def test_the_error_classes_are_the_clis_exit_statuses(self):
        # docs/errors.md: 1 InputError (ValueError), 2 Incomplete, 3 IoError (OSError), 4 InternalError.
        self.assertTrue(issubclass(hardpoint.InputError, ValueError))
        self.assertTrue(issubclass(hardpoint.ModelError, hardpoint.InputError))
        # A design that cannot be swept: `hardpoint evaluate` exits 1 for it.
        self.assertTrue(issubclass(hardpoint.Infeasible, hardpoint.InputError))
        self.assertTrue(issubclass(hardpoint.Incomplete, RuntimeError))
        self.assertTrue(issubclass(hardpoint.IoError, OSError))
        self.assertTrue(issubclass(hardpoint.InternalError, RuntimeError))

    def test_model_file_with_a_typo_raises_the_cli_message(self):
        bad = os.path.join(self.dir, "typo.yaml")
        with open(GT3) as f:
            text = f.read()
        self.assertIn("vehicle:", text)
        with open(bad, "w") as f:
            f.write(text.replace("vehicle:", "vehicel:", 1))
        message, status = cli_error("check", bad)
        self.assertEqual(status, 1)
        with self.assertRaises(ValueError) as e:
            hardpoint.Model.load(bad)
        self.assertEqual(str(e.exception), message)
        self.assertIn("typo.yaml", message)

    def test_bad_sweeps_raise(self):
        m = hardpoint.Model.load(GT3)
        with self.assertRaisesRegex(ValueError, "unknown motion 'bounce'"):
            m.simulate("bounce", -10, 10, 5)
        with self.assertRaisesRegex(ValueError, "unknown motion 'yaw'"):
            m.simulate("heave", -10, 10, 5, hold={"yaw": 1})
        with self.assertRaises(ValueError):
            m.simulate("heave", -10, 10, 0)  # a zero step: SweepSpec::validate
        # numbers beyond the bound of every input (1e9), as the CLI's --range refuses them
        with self.assertRaisesRegex(hardpoint.InputError, "sweep range: -1e\\+12 is too large \\(numbers are at most 1e\\+09"):
            m.simulate("heave", -1e12, 1e12, 1e11)
        with self.assertRaisesRegex(hardpoint.InputError, "held roll: 1e\\+12 is too large"):
            m.simulate("heave", -10, 10, 5, hold={"roll": 1e12})
        with self.assertRaisesRegex(ValueError, "roll_axis: expected 'instant' or"):
            m.simulate("roll", -1, 1, 1, roll_axis="instantaneous")
        with self.assertRaisesRegex(ValueError, "pitch_axis: expected 'instant' or"):
            m.simulate("pitch", -1, 1, 1, pitch_axis=(1, 2, 3))


class Optimize(Scratch):
    def test_run_progress_stop_and_resume_equal_the_cli_run(self):
        whole = os.path.join(self.dir, "cli")
        self.assertEqual(cli("optimize", RUN01, "--out", whole, "--generations", "6", "--quiet").returncode, 0)
        rows = []
        out = os.path.join(self.dir, "py")

        def progress(row):
            rows.append(row["generation"])
            return row["generation"] < 3  # stop after generation 3

        first = hardpoint.optimize(RUN01, out=out, generations=6, progress=progress)
        self.assertEqual(rows, [0, 1, 2, 3])
        self.assertFalse(first["complete"])
        done = hardpoint.optimize(resume=out)
        self.assertTrue(done["complete"])
        self.assertEqual(done["generations"], 6)
        self.assertEqual(done["evaluations"], 50 * 7)  # population 50, initial + 6 generations
        for name in ("population.csv", "pareto.csv", "best.yaml"):
            with open(os.path.join(whole, name)) as a, open(os.path.join(out, name)) as b:
                self.assertEqual(a.read(), b.read(), name)

        # evaluate: the study's objectives on the baseline and on best.yaml, as objectives.csv has them.
        with open(os.path.join(whole, "objectives.csv"), newline="") as f:
            row = next(csv.DictReader(f))
        baseline = hardpoint.evaluate(RUN01)
        self.assertAlmostEqual(baseline["objectives"]["bump_steer"], float(row["baseline_fitness"]), places=12)
        self.assertEqual(baseline["overall"], baseline["objectives"]["bump_steer"])
        self.assertEqual(baseline["curves"]["bump_steer"]["output"].shape, (21,))
        best = hardpoint.evaluate(RUN01, model=os.path.join(whole, "best.yaml"))
        self.assertAlmostEqual(best["objectives"]["bump_steer"], float(row["best_fitness"]), places=6)

    def test_bad_study_raises_the_cli_message(self):
        missing = os.path.join(self.dir, "missing.yaml")
        message, status = cli_error("optimize", missing, "--out", os.path.join(self.dir, "x"))
        self.assertEqual(status, 3)
        with self.assertRaises(hardpoint.IoError) as e:
            hardpoint.optimize(missing, out=os.path.join(self.dir, "y"))
        self.assertEqual(str(e.exception), message)

    def test_an_exception_in_progress_stops_the_run_and_propagates(self):
        def progress(row):
            raise ZeroDivisionError("from the callback")

        with self.assertRaisesRegex(ZeroDivisionError, "from the callback"):
            hardpoint.optimize(RUN01, out=os.path.join(self.dir, "z"), generations=5, progress=progress)


CASES = os.path.join(SOURCE, "examples", "gt3", "load-cases.yaml")
CORNERS = ("fl", "fr", "rl", "rr")


class Forces(Scratch):
    """Model.forces and simulate(load=...) (docs/python.md, docs/forces.md)."""

    def test_forces_equal_the_cli_json(self):
        # One case with every key, as a load-case file (for the CLI and Model.forces) and as a dict.
        load = {"fl": {"Fx": -900, "Fy": 2400, "Fz": 1500, "Mx": 12, "My": -30, "Mz": 60},
                "fr": {"Fy": 7900, "Fz": 4900, "Mz": 180, "wheel_centre": {"Fx": 800, "Fy": -50, "Fz": 20}},
                "rl": {"Fz": 2200, "wheel_centre": {"Fx": 3500}}, "rr": {}}
        cases = os.path.join(self.dir, "case.yaml")
        with open(cases, "w") as f:
            f.write("cases:\n  every_key:\n")
            for c, w in load.items():
                keys = ", ".join(f"{k}: {v}" if k != "wheel_centre" else
                                 "wheel_centre: {" + ", ".join(f"{a}: {b}" for a, b in v.items()) + "}" for k, v in w.items())
                f.write(f"    {c}: {{{keys}}}\n")
        path = os.path.join(self.dir, "forces.json")
        done = cli("forces", GT3, "--case", cases, "--motion", "roll=0.5", "--json", path, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(path) as f:
            want = json.load(f)["cases"][0]["corners"]
        m = hardpoint.Model.load(GT3)
        for given in (load, cases):
            got = m.forces(given, pose={"roll": 0.5})
            for corner in CORNERS:
                self.assertEqual(list(got[corner]["members"]), [t["name"] for t in want[corner]["members"]])
                for t in want[corner]["members"]:
                    self.assertAlmostEqual(got[corner]["members"][t["name"]], t["force_N"], delta=1e-9 * abs(t["force_N"]) + 1e-9,
                                           msg=f"{given if given is cases else 'dict'} {corner} {t['name']}")
                for p in want[corner]["pickups"]:
                    np.testing.assert_allclose(got[corner]["pickups"][p["point"]], p["force_N"], rtol=1e-12, atol=1e-9)

    def test_statics_are_linear_and_mirror_symmetric(self):
        # At a fixed pose the members' forces are linear in the load: twice the load, twice
        # every force. GT3 is a mirror image: a right wheel's load mirrored (Fy, Mx, Mz
        # negated) from the left's gives the left's member forces.
        m = hardpoint.Model.load(GT3)
        left = {"Fx": -900, "Fy": 2100, "Fz": 3500, "Mx": 15, "Mz": 40, "wheel_centre": {"Fx": 300}}
        right = dict(left, Fy=-2100, Mx=-15, Mz=-40)
        load = {"fl": left, "fr": right, "rl": {"Fz": 2000}, "rr": {"Fz": 2000}}
        double = {c: {k: (2 * v if k != "wheel_centre" else {"Fx": 2 * v["Fx"]}) for k, v in w.items()} for c, w in load.items()}
        once, twice = m.forces(load), m.forces(double)
        for c in CORNERS:
            for name, t in once[c]["members"].items():
                self.assertAlmostEqual(twice[c]["members"][name], 2 * t, delta=1e-9 * max(1, abs(t)), msg=c + " " + name)
        for name, t in once["fl"]["members"].items():
            self.assertAlmostEqual(once["fr"]["members"][name], t, delta=1e-9 * max(1, abs(t)), msg=name)
        self.assertGreater(max(abs(t) for t in once["fl"]["members"].values()), 1000)

    def test_a_sweep_under_a_load_has_the_forces_at_each_step(self):
        m = hardpoint.Model.load(GT3)
        r = m.simulate("heave", -20, 20, 10, load=CASES, case="braking")
        self.assertTrue(r.complete, r.failures)
        heave = list(r["heave_mm"])
        for step in (0, 3):
            f = m.forces(CASES, case="braking", pose={"heave": heave[step]})
            for c in CORNERS:
                for name, t in f[c]["members"].items():
                    self.assertAlmostEqual(r[f"force_{name}_{c}"][step], t, delta=1e-9 * max(1, abs(t)))
        self.assertEqual(r.units["force_tie_rod_fl"], "N")

    def test_named_cases_as_the_cli(self):
        fsae = os.path.join(SOURCE, "examples", "fsae", "model.yaml")
        m = hardpoint.Model.load(fsae)
        # A bump of 3 G: the tyres carry three times the car's weight (300 kg).
        bump = m.forces("bump")
        self.assertAlmostEqual(sum(bump[c]["load"]["Fz"] for c in CORNERS), 3 * 300 * 9.81, delta=1e-9)
        path = os.path.join(self.dir, "cornering.json")
        done = cli("forces", fsae, "--case", "cornering", "--lateral-g", "1.2", "--lltd-front", "0.4", "--inboard-brakes",
                   "--json", path, "--quiet")
        self.assertEqual(done.returncode, 0, done.stderr)
        with open(path) as f:
            want = json.load(f)["cases"][0]["corners"]
        got = m.forces("cornering", conditions={"lateral_g": 1.2, "lltd_front": 0.4, "inboard_brakes": True})
        for c in CORNERS:
            self.assertEqual([got[c]["load"][k] for k in ("Fx", "Fy", "Fz")], want[c]["load"]["contact_patch_force_N"])
            for t in want[c]["members"]:
                self.assertAlmostEqual(got[c]["members"][t["name"]], t["force_N"], delta=1e-9 * abs(t["force_N"]) + 1e-9)
        r = m.simulate("heave", -10, 10, 10, load="braking", conditions={"longitudinal_g": -1.0})
        self.assertTrue(r.complete, r.failures)
        self.assertIn("force_push_rod_fl", r)
        with self.assertRaisesRegex(KeyError, "conditions: unknown key 'lateral'"):
            m.forces("cornering", conditions={"lateral": 1})
        with self.assertRaisesRegex(ValueError, r"conditions\['lltd_front'\]: expected a share, 0..1, got 2"):
            m.forces("cornering", conditions={"lltd_front": 2})
        with self.assertRaisesRegex(TypeError, "conditions: only with a named case"):
            m.forces(CASES, conditions={"lateral_g": 1})
        with self.assertRaisesRegex(hardpoint.InputError, "not a named case"):
            m.forces("nothing")
        with self.assertRaisesRegex(hardpoint.InputError, "no front.spring_rate: give --lltd-front"):
            hardpoint.Model.load(GT3).forces("cornering")

    def test_bad_loads_raise(self):
        m = hardpoint.Model.load(GT3)
        none = {c: {} for c in CORNERS}
        for load, kind, text in [
                ({"fl": {}}, KeyError, "no load for corner 'fr'"),
                (dict(none, fl={"Fq": 1}), KeyError, "load['fl']: unknown key 'Fq'"),
                (dict(none, fl={"Fz": float("nan")}), ValueError, "load['fl']['Fz']: expected a finite number"),
                (dict(none, fl={"wheel_centre": {"Mz": 1}}), KeyError, "load['fl']['wheel_centre']: unknown key 'Mz'"),
                (dict(none, xx={}), KeyError, "'xx' is not a corner of the model"),
                (dict(none, fl=5), TypeError, "load['fl']: expected a dict"),
                (CASES, hardpoint.InputError, "give one of its cases with case= (it has: braking, left_turn, traction)")]:
            with self.assertRaises(kind, msg=text) as e:
                m.forces(load)
            self.assertIn(text, str(e.exception))
        with self.assertRaisesRegex(hardpoint.InputError, "no case 'x'"):
            m.simulate("heave", -1, 1, 1, load=CASES, case="x")
        with self.assertRaisesRegex(TypeError, "case, conditions: only with a load"):
            m.simulate("heave", -1, 1, 1, case="braking")
        with self.assertRaisesRegex(hardpoint.InputError, "the pose cannot be solved: corner fl"):
            m.forces(none, pose={"heave": 1000})


if __name__ == "__main__":
    unittest.main()
