"""Threads sweeping, checking and saving a Model while another assigns its points (CTest
python_threads; scripts/check-sanitizers runs it under AddressSanitizer). Before each method
kept its own reference to the model, an assignment freed the model a sweep was reading
(valgrind: 407 invalid reads). Exits 0 when every sweep completed with the right shape."""
import os
import sys
import tempfile
import threading

import hardpoint

SOURCE = os.environ["HARDPOINT_SOURCE_DIR"]
m = hardpoint.Model.load(os.path.join(SOURCE, "examples", "gt3", "gt3.yaml"))
x, y, z = m.points["CHAS_TiePnt_front"]
rounds = int(os.environ.get("ROUNDS", "40"))
errors = []
scratch = tempfile.mkdtemp(prefix="hp_race_")


def mutate():
    for i in range(4 * rounds):
        m.points = {"CHAS_TiePnt_front": (x, y, z + (i % 5) * 0.5)}


def use(k):
    try:
        for i in range(rounds):
            r = m.simulate("heave", -20, 20, 10)
            if len(r) != 5 or not r.complete:
                errors.append(f"thread {k}: a sweep of {len(r)} steps")
            m.check()
            m.save(os.path.join(scratch, f"m{k}.yaml"))
    except Exception as e:  # noqa: BLE001 - any failure is the finding
        errors.append(f"thread {k}: {e!r}")


threads = [threading.Thread(target=mutate)] + [threading.Thread(target=use, args=(k,)) for k in range(3)]
for t in threads:
    t.start()
for t in threads:
    t.join()
for name in os.listdir(scratch):
    os.remove(os.path.join(scratch, name))
os.rmdir(scratch)
if errors:
    sys.exit("\n".join(errors))
print(f"threads: {rounds} rounds of 3 threads sweeping while the points changed {4 * rounds} times")
