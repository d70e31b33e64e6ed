"""Imports the installed suspsim package (not the build tree's) and runs one scenario."""
import os
import sys

import suspsim

assert suspsim.__file__.startswith(os.environ["PYTHONPATH"]), suspsim.__file__
r = suspsim.simulate(sys.argv[1])
assert r.status["ok"], r.status
print("python:", suspsim.__file__, r.status["reason"], len(r), "samples")
