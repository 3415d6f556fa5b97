"""scipy's differential evolution on a hardpoint study (docs/python.md, "Outside optimizers").

    PYTHONPATH=build/python /usr/bin/python3 examples/python/differential_evolution.py \
        examples/parametric/run01.yaml best-de.yaml [MAXITER]

hardpoint.Study gives the design variables' bounds (each point's region's bounding box) and
scores whole generations at once: scipy's vectorized mode hands over every trial vector of a
generation, which evaluate_batch spreads over the cores. A point outside its region (the
bounds are boxes, a region may be a sphere or have keep-outs) is penalised by its distance
outside, as scipy knows nothing of regions; a design that cannot be swept scores infinity.
The best design is written as a model file and scored once more with hardpoint.evaluate."""
import sys

import numpy as np
from scipy.optimize import differential_evolution

import hardpoint

study_file, out = sys.argv[1], sys.argv[2]
maxiter = int(sys.argv[3]) if len(sys.argv) > 3 else 30
study = hardpoint.Study.load(study_file)
PENALTY = 10.0  # per mm outside a region
evaluations = 0


def fitness(X):
    """scipy's vectorized call: X has one design per column."""
    global evaluations
    evaluations += X.shape[1]
    scores = study.evaluate_batch(X.T)
    return scores["overall"] + PENALTY * scores["constraints"].sum(axis=1)


result = differential_evolution(fitness, study.bounds, vectorized=True, updating="deferred", maxiter=maxiter,
                                popsize=10, seed=1, polish=False, tol=1e-8)
baseline = study.evaluate(study.baseline)["overall"]
best = study.evaluate(result.x)
print(f"{study.name}: differential evolution, {result.nit} generations, {evaluations} evaluations: overall fitness "
      f"{baseline:.6g} (baseline) -> {best['overall']:.6g}")
study.save_design(result.x, out)
check = hardpoint.evaluate(study_file, model=out)
assert np.isclose(check["overall"], best["overall"], rtol=1e-9), (check["overall"], best["overall"])
print(f"best design written to {out}")
