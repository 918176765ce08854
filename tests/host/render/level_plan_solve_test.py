"""`adit render --level-plan NAME` solves the model only when the plan's field
needs the solution. The seismic example is copied with its solver set to one
that does not exist, so any solve fails: the velocity plan (a grid an importer
read) still renders with no 'solved' line, while the whole model and a plan of
sigma1 on the model's own grid fail naming the missing solver.

usage: level_plan_solve_test.py ADIT EXAMPLES_DIR OUT_DIR
"""
import json
import os
import shutil
import subprocess
import sys

adit, examples, out = (os.path.abspath(a) for a in sys.argv[1:4])
shutil.rmtree(out, ignore_errors=True)
os.makedirs(out)
for name in os.listdir(examples):
    if name.startswith("powerhouse_") and not name.endswith(".adit"):
        shutil.copy(os.path.join(examples, name), out)
with open(os.path.join(examples, "powerhouse_seismic.adit")) as f:
    model = json.load(f)
model.setdefault("analysis", {})["solver"] = "adit.solver.missing"
stress_plan = dict(model["level_plans"][0], name="stress plan", field="sigma1", grid="volume",
                   parameters={"count": 8})
model["level_plans"].append(stress_plan)
with open(os.path.join(out, "broken.adit"), "w") as f:
    json.dump(model, f, indent=1)

env = dict(os.environ, ADIT_KEPT_RESULTS="off")
env.pop("DISPLAY", None)


def render(*extra):
    run = subprocess.run([adit, "render", "broken.adit", "--width", "320", "--height", "200", *extra],
                         cwd=out, env=env, capture_output=True, text=True, timeout=200)
    return run.returncode, run.stdout, run.stderr


failures = []
code, stdout, stderr = render("--level-plan", "level 10", "-o", "velocity.png")
if code != 0 or not os.path.isfile(os.path.join(out, "velocity.png")):
    failures.append("velocity plan: exit %d, stderr:\n%s" % (code, stderr))
if "solved" in stdout or "time:" in stdout or "no solver" in stderr:
    failures.append("velocity plan solved:\n" + stdout + stderr)

for what, extra in (("whole model", ()), ("sigma1 plan", ("--level-plan", "stress plan"))):
    code, stdout, stderr = render(*extra, "-o", "x.png")
    if code == 0 or "no solver 'adit.solver.missing'" not in stderr:
        failures.append("%s did not try the missing solver: exit %d\n%s" % (what, code, stderr))

for f in failures:
    print("FAIL:", f)
sys.exit(1 if failures else 0)
