#!/usr/bin/env bash
# Help that tells the truth (issue 23, item 6): for every subcommand, every option its --help
# lists is run, with every value the help offers (CLI11's {a,b,c} sets and "comma-separated:
# a, b, c" lists), and must be accepted by that command:
#  - the command exits 0 (the base arguments make each run a tiny, valid one: 16x9);
#  - no warning names the option, unless its help says it is ignored or warns;
#  - an option whose help names an output FILE (or .png/.json/.exr) writes that file;
#  - a switch whose help starts "print the" changes what the command prints.
# A listed value the command refuses (dump's old `--lighting forward`), an option it does not
# know, a warning its help does not announce (view's old `--backend egl`), an output it does
# not write or a "print the" switch that prints nothing new fails. (An option ignored without
# a word and with no output of its own, as bench's old `--lighting`, is beyond what a run can
# tell.) A self-check feeds the checker help lines that lie and requires it to catch them,
# and each command must yield at least 5 options and the whole run 60, so this test cannot
# pass without checking anything.
# Runs the viewer under xvfb-run when there is one (SPEC 10 needs a display); otherwise its
# options are left out, with a note.
source "$(dirname "$0")/lib.sh" "$@"

"$GBR" render --size 16x9 -o "$WORK/a.png" --quiet || fail "the diff inputs"
cp "$WORK/a.png" "$WORK/b.png"

WITH_VIEW=1
RUNNER=()
if command -v xvfb-run >/dev/null; then RUNNER=(xvfb-run -a -s "-screen 0 640x480x24"); else
    WITH_VIEW=0; echo "note: xvfb-run not found; gbr view's options are left out"; fi

"${RUNNER[@]}" python3 - "$GBR" "$SOURCE_DIR" "$WORK" "$WITH_VIEW" <<'PY'
import os, re, subprocess, sys

gbr, source, work, with_view = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4] == "1"
scene = os.path.join(source, "scenes", "point.json")
W = lambda name: os.path.join(work, name)

# Each command's base: a small run that succeeds. An option given again replaces its base value.
BASE = {
    "render": ["--size", "16x9", "-o", W("r.png")],
    "dump": ["--size", "16x9", "-o", W("d.exr")],
    "reference": ["--size", "16x9", "-o", W("ref.exr")],
    "diff": [W("a.png"), W("b.png")],
    "bench": ["--size", "16x9", "--lights", "2", "--strategies", "deferred-naive", "--frames", "1",
              "--warmup", "0", "--error-size", "16x9", "--out", W("bench")],
    "info": [scene],
    "view": ["--size", "16x9", "--frames", "1"],
}
if not with_view:
    del BASE["view"]
# Values for options whose help offers none (or whose default is too big for a quick run).
SAMPLE = {
    "--size": "16x9", "--camera": "auto", "--stats": W("stats.json"), "--screenshot": W("shot.png"),
    "--lights": "3", "--frames": "1", "--warmup": "1", "--out": W("bench2"), "--error-size": "16x9",
    "--max-abs": "1", "--min-psnr": "1", "--samples": "2", "--budget-s": "60", "--threads": "1",
    "--shard": "1/2", "--merge": W("bench"), "--shadowed-spots": "1",
}
# Values for TEXT options whose namesake elsewhere is a number (render's --exposure X|auto, diff's
# --exposure FLOAT=1, which takes its default).
SAMPLE_TEXT = {"--exposure": "auto"}
OUTPUT = {"render": W("r2.png"), "dump": W("d2.exr"), "reference": W("ref2.exr")}
# Options that work only with others (CLI11's "Needs:"), and --frames, whose -o is a pattern: the
# run adds these, replacing the base's values of the same options.
SEQUENCE = {"render": ["--frames", "1", "-o", W("seq.#.png")], "dump": ["--frames", "1", "-o", W("seq.#.exr")]}
COMPANIONS = {(c, o): SEQUENCE[c] for c in SEQUENCE for o in ("--fps", "--overwrite")}
COMPANIONS.update({(c, "--frames"): SEQUENCE[c][2:] for c in SEQUENCE})
# Options that take the place of a run: --merge joins the base run's --out (a whole run is shard
# 1/1) and refuses the run's options, so its base is --out alone.
OWN_BASE = {("bench", "--merge"): ["--out", W("merged")]}


def help_options(text):
    """[([names], [values], description, takes a value)] of the option lines of a CLI11 --help."""
    out, lines = [], text.splitlines()
    in_options = False
    for i, line in enumerate(lines):
        if re.match(r"^\S.*:$", line):
            in_options = line.startswith("Options")
            continue
        m = re.match(r"^  (-\S+)(.*)$", line)
        if not in_options or not m:
            continue
        names = m.group(1).split(",")
        name = next((n for n in names if n.startswith("--")), names[0])
        if name in ("--help", "--help-all"):
            continue
        # CLI11 2.1: "  NAMES TYPE[:{a,b}][=DEFAULT] [REQUIRED|Needs: ..|Excludes: ..]  DESCRIPTION",
        # the description on the next line when the left part is too wide.
        rest = m.group(2)
        head, _, desc = ("", "", rest) if rest.startswith("  ") or not rest else rest[1:].partition("  ")
        if not desc.strip() and i + 1 < len(lines) and lines[i + 1].startswith(" " * 8):
            desc = lines[i + 1]
        desc = " ".join(desc.split())
        kind = head.split()[0] if head.split() else ""
        if kind in ("REQUIRED", "Excludes:", "Needs:"):
            kind = ""
        default = re.search(r"=([^\s{}]+)$", kind)
        values = []
        braced = re.search(r":\{([^}]*)\}", kind)
        listed = re.search(r"comma-separated[^:]*: (.*)$", desc)
        if braced:
            values = braced.group(1).split(",")
        elif listed:
            items = re.sub(r"\([^)]*\)", "", listed.group(1)).split(",")
            values = [v.strip().rstrip(".") for v in items if v.strip()]
        elif name in SAMPLE_TEXT and kind.startswith("TEXT"):
            values = [SAMPLE_TEXT[name]]
        elif name in SAMPLE and kind:
            values = [SAMPLE[name]]
        elif default and kind:
            values = [default.group(1)]
        elif kind:
            values = [None]  # no value known: reported
        out.append((names, values, desc, bool(kind)))
    return out


def run(args):
    p = subprocess.run([gbr] + args, capture_output=True, text=True, timeout=300)
    return p.returncode, p.stdout, p.stderr


def check(command, options, base):
    """Failures, one line each, for `command` with the listed `options`."""
    failures, runs = [], 0
    _, base_out, base_err = run([command] + base)
    for names, values, desc, takes_value in options:
        name = next((n for n in names if n.startswith("--")), names[0])
        for value in (values if takes_value else [None]):
            if name in ("-o", "--output") and command in OUTPUT:
                value = OUTPUT[command]
            if takes_value and value is None:
                failures.append("%s %s: its help offers no value and SAMPLE has none" % (command, name))
                continue
            args = list(OWN_BASE.get((command, name), base))
            for alias in names:  # replace the base's value
                if alias in args:
                    k = args.index(alias)
                    del args[k:k + 2]
            args += [name] + ([value] if takes_value else [])
            companions = COMPANIONS.get((command, name), [])
            for k in range(0, len(companions), 2):
                if companions[k] in args and companions[k] != name:
                    j = args.index(companions[k])
                    del args[j:j + 2]
            args += [c for k in range(0, len(companions), 2) if companions[k] != name
                     for c in companions[k:k + 2]]
            what = "gbr %s %s%s" % (command, name, " " + value if takes_value else "")
            wants_file = takes_value and re.search(r"FILE|\.png|\.json|\.exr|output", desc) and value.startswith(work)
            if wants_file and os.path.exists(value) and not os.path.isdir(value):
                os.remove(value)
            code, out, err = run([command] + args)
            runs += 1
            if code != 0:
                first = (err.strip().splitlines() or ["(no message)"])[-1]
                failures.append("%s: exit %d: %s" % (what, code, first))
                continue
            warned = [l for l in err.splitlines() if "warning:" in l and name in l]
            if warned and not re.search(r"ignored|warns", desc):
                failures.append("%s: warns (%s) but its help does not say so" % (what, warned[0]))
            if wants_file and not os.path.exists(value):
                failures.append("%s: its help names an output, and nothing was written there" % what)
            if not takes_value and desc.startswith("print the") and out == base_out:
                failures.append("%s: its help says it prints something; stdout is as without it" % what)
    return failures, runs


total_runs, failures = 0, []
for command, base in BASE.items():
    text = run([command, "--help"])[1]
    options = help_options(text)
    if len(options) < 5:
        failures.append("gbr %s --help: only %d options parsed (the help format changed?)" % (command, len(options)))
    f, n = check(command, options, base)
    print("gbr %s: %d options, %d runs, %d failures" % (command, len(options), n, len(f)))
    failures += f
    total_runs += n

# The self-check: help lines that lie must be caught. A value the command refuses (forward for
# a dump, as its help once listed), an option it does not have, a value no command takes, and a
# "print the" switch that prints nothing new. (The output rule has no real option to lie with:
# every option that takes a path checks it; the runs above check that --stats, --screenshot
# and -o write their files.)
lies = """Options:
  --lighting TEXT:{forward}   lighting strategy
  --no-such-option            a switch
  --gbuffer TEXT:{tiny}       G-buffer layout
  --allow-energy-gain         print the plan
"""
caught, _ = check("dump", help_options(lies), BASE["dump"])
for lie in ("--lighting forward", "--no-such-option", "--gbuffer tiny", "--allow-energy-gain"):
    if not any(lie in c for c in caught):
        failures.append("self-check: a help line offering '%s' was not caught" % lie)

for f in failures:
    print("FAIL: " + f)
print("%d runs, %d failures" % (total_runs, len(failures)))
sys.exit(1 if failures or total_runs < 60 else 0)
PY
rc=$?
if ((rc == 0)); then pass "every option --help lists is accepted by its command"; else
    fail "options that --help lists and the command refuses or ignores (above)"; fi

finish
