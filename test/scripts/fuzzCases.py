"""Mutation fuzzing of a case's dictionaries (called by fuzzCaseDictionaries).

Builds one coarse dam-break case (blockMesh, setFields once), then for each
of N mutations copies it, changes one entry of constant/sphProperties or
system/controlDict with Debian's foamDictionary, and runs sphSedimentFoam
for a few steps under a time limit.  Outcomes:
  valid   exit 0 and "End" in the log
  error   exit 1 with FOAM FATAL (IO) ERROR in the log; an IO error must
          name the mutated keyword (or its dictionary)
  FAIL    anything else: a signal (SIGSEGV, SIGFPE...), a hang (time
          limit), another exit code, or an IO error that names neither
The random seed is fixed, so a failure is reproducible.
"""
import os, random, shutil, subprocess, sys

n = int(sys.argv[1])
random.seed(20261213)
root = os.path.abspath("test/run/fuzz")
base = os.path.join(root, "base")
shutil.rmtree(root, ignore_errors=True)
os.makedirs(root)
src = "tutorials/water/damBreak"
for d in ("system", "constant"):
    shutil.copytree(os.path.join(src, d), os.path.join(base, d))
shutil.copytree(os.path.join(src, "0.orig"), os.path.join(base, "0"))


def foamDict(path, *args):
    r = subprocess.run(["foamDictionary", path, *args], capture_output=True, text=True)
    return r.returncode, r.stdout


sph = os.path.join(base, "constant/sphProperties")
ctrl = os.path.join(base, "system/controlDict")
foamDict(sph, "-entry", "dp", "-set", "0.01143")
foamDict(sph, "-entry", "reportInterval", "-set", "1000000")
foamDict(ctrl, "-entry", "endTime", "-set", "0.002")
foamDict(ctrl, "-entry", "writeInterval", "-set", "0.001")
for tool in ("blockMesh", "setFields"):
    subprocess.run([tool, "-case", base], capture_output=True, check=True)

# Entry paths to mutate: sphProperties (top level and one level down) and
# the controlDict's time control
entries = []
rc, out = foamDict(sph, "-keywords")
for key in out.split():
    entries.append(("constant/sphProperties", key))
    rc2, sub = foamDict(sph, "-entry", key, "-keywords")
    if rc2 == 0:
        for k in sub.split():
            entries.append(("constant/sphProperties", key + "/" + k))
for key in ("endTime", "deltaT", "maxDeltaT", "writeInterval", "writeControl", "startFrom"):
    entries.append(("system/controlDict", key))

values = ["-1", "0", "1e30", "-1e-30", "nan", "fuzzWord", "(1 2 3)", "{ }",
          "0.5", "7", "on", "Tait", "none", "\"text\""]

outcomes = {"valid": 0, "error": 0}
failures = []
for i in range(n):
    fileName, key = random.choice(entries)
    case = os.path.join(root, "case")
    shutil.rmtree(case, ignore_errors=True)
    shutil.copytree(base, case, symlinks=True)
    target = os.path.join(case, fileName)
    entry = key.replace("/", ".") if False else key
    if random.random() < 0.3:
        action, value = "remove", None
        foamDict(target, "-entry", entry, "-remove")
    else:
        action = "set"
        rc, current = foamDict(target, "-entry", entry, "-value")
        # A huge endTime is a valid long run, not bad input: it would only
        # time out (the harness's own limit), so it is not drawn for it
        value = random.choice([v for v in values if not (key == "endTime" and v == "1e30")])
        if rc == 0 and current.strip() and current.strip()[0].isalpha() and random.random() < 0.5:
            value = current.strip() + "X"     # misspelt model name
        foamDict(target, "-entry", entry, "-set", value)

    try:
        r = subprocess.run(["sphSedimentFoam", "-case", case], capture_output=True,
                           text=True, timeout=60)
        rc, log = r.returncode, r.stdout + r.stderr
    except subprocess.TimeoutExpired:
        rc, log = "timeout", ""
    what = "%s %s %s%s" % (fileName, key, action, "" if value is None else " " + value)
    last = key.split("/")[-1]
    if rc == 0 and "\nEnd" in log:
        outcomes["valid"] += 1
    elif rc == 1 and ("FOAM FATAL IO ERROR" in log or "FOAM FATAL ERROR" in log):
        named = last in log or os.path.basename(fileName) in log
        if "FOAM FATAL IO ERROR" in log and not named:
            failures.append((what, "IO error names neither keyword nor file"))
        else:
            outcomes["error"] += 1
    else:
        tail = "\n".join(log.splitlines()[-6:])
        failures.append((what, "exit %s\n%s" % (rc, tail)))

for what, why in failures:
    print("FAIL %s: %s" % (what, why))
print("%d mutated cases: %d valid runs, %d clean errors, %d failures"
      % (n, outcomes["valid"], outcomes["error"], len(failures)))
sys.exit(1 if failures else 0)
