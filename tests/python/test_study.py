"""hardpoint.Study for outside optimizers, and the Model's edges (CTest python_study).
Needs HARDPOINT_BINARY_DIR and HARDPOINT_SOURCE_DIR, and PYTHONPATH=<build>/python."""
import csv
import json
import math
import os
import pathlib
import pickle
import re
import subprocess
import unittest
import warnings

import numpy as np

import hardpoint
from test_hardpoint import CLI, GT3, RUN01, SOURCE, Scratch

CASE = os.path.join(SOURCE, "examples", "gt3", "case-study.yaml")
CONSTRAINED = os.path.join(SOURCE, "examples", "gt3", "case-study-constrained.yaml")
KC = os.path.join(SOURCE, "examples", "fsae", "study-kc.yaml")


def load(path):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", hardpoint.StudyWarning)
        return hardpoint.Study.load(path)


def designs(study, n, seed):
    """The baseline and n designs drawn uniformly in the coordinates' bounds."""
    rng = np.random.default_rng(seed)
    b = study.bounds
    return np.vstack([study.baseline, b[:, 0] + (b[:, 1] - b[:, 0]) * rng.random((n, study.dimension))])


class Evaluation(Scratch):
    def test_batch_equals_hardpoint_evaluate_for_the_same_designs(self):
        for path, n in ((RUN01, 4), (CASE, 2)):
            s = load(path)
            X = designs(s, n, 7)
            batch = s.evaluate_batch(X, threads=2)
            self.assertEqual(batch["objectives"].shape, (n + 1, len(s.objectives)))
            for i, x in enumerate(X):
                model = os.path.join(self.dir, f"design{i}.yaml")
                table = os.path.join(self.dir, f"design{i}.csv")
                s.save_design(x, model)
                done = subprocess.run([CLI, "evaluate", path, "--design", model, "--csv", table],
                                      capture_output=True, text=True)
                if not batch["feasible"][i]:
                    self.assertNotEqual(done.returncode, 0, f"{path} design {i}")
                    self.assertTrue(np.all(np.isinf(batch["objectives"][i])))
                    self.assertEqual(batch["overall"][i], math.inf)
                    continue
                self.assertEqual(done.returncode, 0, done.stderr)
                with open(table, newline="") as f:
                    rows = list(csv.DictReader(f))
                self.assertEqual([r["objective"] for r in rows], s.objectives)
                fitness = np.array([float(r["fitness"]) for r in rows])
                np.testing.assert_allclose(batch["objectives"][i], fitness, rtol=1e-12, atol=0, err_msg=f"{path} {i}")
                # eq. 31: the mean of the objectives
                self.assertAlmostEqual(batch["overall"][i], fitness.mean(), delta=1e-12 * fitness.mean())
            self.assertTrue(batch["feasible"][0], "the baseline")

    def test_overall_is_the_study_s_overall(self):
        with open(CASE) as f:
            text = f.read()
        self.assertNotIn("\noverall:", text)
        text = text.replace("\nmodel: gt3.yaml", "\nmodel: " + GT3 + "\noverall: max", 1)
        path = os.path.join(self.dir, "max.yaml")
        with open(path, "w") as f:
            f.write(text)
        s = load(path)
        r = s.evaluate(s.baseline)
        self.assertEqual(r["overall"], r["objectives"].max())
        self.assertNotAlmostEqual(r["overall"], r["objectives"].mean())
        self.assertEqual(s.evaluate_batch(np.array([s.baseline]), threads=1)["overall"][0], r["overall"])

    def test_single_threaded_and_batch_agree_bit_for_bit(self):
        s = load(RUN01)
        X = designs(s, 5, 3)
        one = s.evaluate_batch(X, threads=1)
        three = s.evaluate_batch(X, threads=3)
        for key in ("objectives", "overall", "constraints", "regions", "feasible"):
            np.testing.assert_array_equal(one[key], three[key], err_msg=key)
        for i, x in enumerate(X):
            r = s.evaluate(x)
            np.testing.assert_array_equal(r["objectives"], one["objectives"][i])
            self.assertEqual(r["overall"], one["overall"][i])
            self.assertEqual(r["feasible"], one["feasible"][i])

    def test_hard_constraints_equal_those_hardpoint_evaluate_prints(self):
        s = load(CONSTRAINED)
        X = designs(s, 3, 11)
        batch = s.evaluate_batch(X, threads=2)
        self.assertEqual(batch["constraints"].shape, (len(X), len(s.constraints)))
        broken = 0
        for i, x in enumerate(X):
            model = os.path.join(self.dir, f"design{i}.yaml")
            s.save_design(x, model)
            done = subprocess.run([CLI, "evaluate", CONSTRAINED, "--design", model], capture_output=True, text=True)
            if done.returncode != 0:  # cannot be swept
                self.assertFalse(batch["feasible"][i])
                self.assertTrue(np.all(np.isinf(batch["constraints"][i])))
                continue
            # the CLI's table: name, hard|soft, violation (6 significant digits), the value
            rows = re.findall(r"^(\S+) +(hard|soft) +(\S+)  ", done.stdout, re.MULTILINE)
            hard = {name: float(v) for name, kind, v in rows if kind == "hard"}
            self.assertEqual(list(hard), s.constraints)
            np.testing.assert_allclose(batch["constraints"][i], [hard[n] for n in s.constraints], rtol=1e-5, atol=0,
                                       err_msg=f"design {i}")
            self.assertEqual(batch["feasible"][i], "every hard constraint kept: a feasible design" in done.stdout)
            self.assertTrue(np.isfinite(batch["overall"][i]), "a design that breaks a constraint is scored")
            broken += any(v > 0 for v in hard.values())
        self.assertGreater(broken, 0, "no design broke a constraint: the test compares only zeros")

    def test_kc_channels_equal_the_kc_commands_summary(self):
        # examples/fsae/study-kc.yaml: objective 1 is |kc_lateral_steer_fl| (target 0), the
        # constraint its distance outside +-0.15 deg/kN over 0.01; `hardpoint kc` with the study's
        # 500 N step runs the whole rig on the design's model file.
        s = load(KC)
        compared = 0
        for i, x in enumerate(designs(s, 3, 5)):
            model = os.path.join(self.dir, f"kc{i}.yaml")
            s.save_design(x, model)
            done = subprocess.run([CLI, "kc", model, "--lateral", "4000:500", "--json", "-"], capture_output=True, text=True)
            if done.returncode != 0:  # another event of the whole rig cannot be followed
                continue
            steer = json.loads(done.stdout)["summary"]["kc_lateral_steer"]["values"]["fl"]
            r = s.evaluate(x)
            self.assertAlmostEqual(r["objectives"][1], abs(steer), delta=1e-9 * abs(steer))
            self.assertAlmostEqual(r["constraints"][0], max(abs(steer) - 0.15, 0) / 0.01, delta=1e-7)
            compared += 1
        self.assertGreaterEqual(compared, 2)

    def test_constraints_measure_the_distance_outside_each_region(self):
        s = load(RUN01)
        x = s.baseline.copy()
        b = s.bounds
        for p, region in enumerate(s.regions):
            self.assertEqual(region["point"], s.points[p])
            if region["type"] == "box":  # numbers: min then max
                np.testing.assert_array_equal(region["numbers"][:3], b[3 * p:3 * p + 3, 0])
                np.testing.assert_array_equal(region["numbers"][3:], b[3 * p:3 * p + 3, 1])
        self.assertEqual(s.regions[0]["type"], "box")
        x[0] = b[0, 1] + 3.0  # 3 mm beyond the first box's upper x, y and z inside
        x[1:3] = (b[1:3, 0] + b[1:3, 1]) / 2
        r = s.evaluate(x)
        self.assertAlmostEqual(r["regions"][0], 3.0, places=9)
        self.assertTrue(np.all(r["regions"][1:] >= 0))

    def test_a_design_that_cannot_be_assembled_is_infeasible(self):
        s = load(RUN01)
        x = s.baseline.copy()
        x[2] += 500.0  # the inner tie-rod point 500 mm up: the steering cannot reach the upright through the heave
        r = s.evaluate(x)
        self.assertFalse(r["feasible"])
        self.assertEqual(r["overall"], math.inf)
        self.assertTrue(np.all(np.isinf(r["objectives"])))

    def test_design_vectors_round_trip_through_model_files(self):
        s = load(RUN01)
        x = designs(s, 1, 5)[1]
        path = pathlib.Path(self.dir) / "d.yaml"
        s.save_design(x, path)
        np.testing.assert_array_equal(s.design_vector(path), x)
        np.testing.assert_array_equal(s.design_vector(s.design(x)), x)
        self.assertEqual(len(s.variables), s.dimension)
        self.assertEqual(s.variables[:3], [s.points[0] + "_x", s.points[0] + "_y", s.points[0] + "_z"])
        self.assertEqual(s.bounds.shape, (s.dimension, 2))

    def test_bad_vectors_name_what_is_wrong(self):
        s = load(RUN01)
        with self.assertRaisesRegex(ValueError, f"expected a vector of {s.dimension} coordinates"):
            s.evaluate(np.zeros(s.dimension + 1))
        x = s.baseline.copy()
        x[4] = math.nan
        with self.assertRaisesRegex(ValueError, s.variables[4] + r"\) is not finite"):
            s.evaluate(x)
        with self.assertRaisesRegex(ValueError, r"shape \(N, %d\), got \(2, 3\)" % s.dimension):
            s.evaluate_batch(np.zeros((2, 3)))
        with self.assertRaisesRegex(ValueError, r"got shape \(1, 2\)"):
            s.evaluate([[1, 2]])

    def test_study_warnings_go_through_python_warnings(self):
        with self.assertWarnsRegex(hardpoint.StudyWarning, "does not contain the baseline point"):
            hardpoint.Study.load(CASE)
        with self.assertWarns(hardpoint.StudyWarning):
            hardpoint.evaluate(CASE)
        with warnings.catch_warnings():
            warnings.simplefilter("error")
            hardpoint.Study.load(RUN01)  # no warning

    def test_a_missing_study_is_an_oserror(self):
        with self.assertRaises(OSError):
            hardpoint.Study.load(os.path.join(self.dir, "missing.yaml"))


class ModelEdges(Scratch):
    def test_point_keys_match_exactly(self):
        m = hardpoint.Model.load(GT3)
        before = m.points
        with self.assertRaisesRegex(KeyError, "CHAS_LowFor_typo_front"):
            m.points = {"CHAS_LowFor_typo_front": (0, 0, 0)}
        with self.assertRaisesRegex(KeyError, "CHAS_StrPnt_front"):  # a MacPherson point, on a double A-arm car
            m.points = {"CHAS_StrPnt_front": (0, 0, 0)}
        self.assertEqual(m.points, before)

    def test_bad_values_name_the_key(self):
        m = hardpoint.Model.load(GT3)
        with self.assertRaisesRegex(TypeError, r"points\['CHAS_TiePnt_front'\]: expected \(x, y, z\) numbers"):
            m.points = {"CHAS_TiePnt_front": ("a", 1, 2)}
        with self.assertRaisesRegex(TypeError, r"hold\['steer'\]: expected a number"):
            m.simulate("heave", -10, 10, 5, hold={"steer": "ninety"})
        for bad in (math.inf, -math.inf, math.nan):
            with self.assertRaisesRegex(ValueError, r"points\['CHAS_TiePnt_front'\]: expected finite coordinates"):
                m.points = {"CHAS_TiePnt_front": (bad, 1, 2)}

    def test_a_missing_model_is_an_oserror_and_paths_are_accepted(self):
        with self.assertRaises(OSError):
            hardpoint.Model.load(pathlib.Path(self.dir) / "missing.yaml")
        m = hardpoint.Model.load(pathlib.Path(GT3))
        m.save(pathlib.Path(self.dir) / "copy.yaml")
        out = pathlib.Path(self.dir) / "run"
        s = hardpoint.optimize(pathlib.Path(RUN01), out=out, generations=1)
        self.assertTrue(s["complete"])
        self.assertTrue((out / "best.yaml").exists())

    def test_models_pickle(self):
        m = hardpoint.Model.load(GT3)
        x, y, z = m.points["CHAS_TiePnt_front"]
        m.points = {"CHAS_TiePnt_front": (x, y, z + 4.25)}
        copy = pickle.loads(pickle.dumps(m))
        self.assertEqual(copy.points, m.points)
        self.assertEqual(copy.name, m.name)
        a, b = m.simulate("heave", -20, 20, 10), copy.simulate("heave", -20, 20, 10)
        for name in a.columns:
            np.testing.assert_array_equal(a[name], b[name], err_msg=name)


if __name__ == "__main__":
    unittest.main()
