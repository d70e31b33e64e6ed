"""The library's layers include only downwards: base < vehicle < road < sensing < actuation <
estimation < control < simulation < analysis < scenario < io < report < sweep (folders of
include/suspsim/ and src/, targets of src/CMakeLists.txt), so the core (base to scenario)
builds without the scenario files' TOML reader, JSON or threads. Exits 1
naming every include that points upwards; fails if it found nothing to check."""
import pathlib
import re
import sys

LAYERS = ["base", "vehicle", "road", "sensing", "actuation", "estimation", "control", "simulation",
          "analysis", "scenario", "io", "report", "sweep"]
root = pathlib.Path(sys.argv[1])
include_re = re.compile(r'#include\s+"(?:suspsim/)?([a-z_]+)/')
checked, bad = 0, []
for top in ("include/suspsim", "src"):
    for f in sorted((root / top).rglob("*")):
        if f.suffix not in (".h", ".cc"):
            continue
        rel = f.relative_to(root / top).parts
        if rel[0] not in LAYERS:
            continue  # the C interface (controller_c.h, plant_c.h, src/c_api) is checked by its links
        own = LAYERS.index(rel[0])
        for n, line in enumerate(f.read_text().splitlines(), 1):
            m = include_re.match(line.strip())
            if not m or m.group(1) not in LAYERS:
                continue
            checked += 1
            if LAYERS.index(m.group(1)) > own:
                bad.append(f"{f.relative_to(root)}:{n}: layer {rel[0]} includes {line.strip()}")
if checked < 100:
    print(f"check_layers: only {checked} includes found under {root}; wrong folder?")
    sys.exit(1)
for b in bad:
    print(b)
print(f"check_layers: {checked} includes, {len(bad)} pointing upwards")
sys.exit(1 if bad else 0)
