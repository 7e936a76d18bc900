"""same_rows.py A.json B.json: true when two gbr bench.json files hold the same rows, in the
same order, every field equal except the timings (fields ending in _ms, and `max_over_min`
and `noisy`, which are derived from them). Timings differ from run to run; everything else
(the row set, strategy choices, pair counts, errors against the reference) is a function of
the scene and the options, so a merged sweep must reproduce a local one exactly. Prints the
first difference otherwise."""
import json
import sys

TIMING_DERIVED = {"noisy", "max_over_min"}


def without_timings(value):
    if isinstance(value, dict):
        return {k: without_timings(v) for k, v in value.items()
                if not k.endswith("_ms") and k not in TIMING_DERIVED}
    if isinstance(value, list):
        return [without_timings(v) for v in value]
    return value


def main(a_path, b_path):
    a = [without_timings(r) for r in json.load(open(a_path))["rows"]]
    b = [without_timings(r) for r in json.load(open(b_path))["rows"]]
    print(f"{a_path}: {len(a)} rows; {b_path}: {len(b)} rows")
    if a == b:
        return 0
    if len(a) != len(b):
        print("different row counts")
    for i, (ra, rb) in enumerate(zip(a, b)):
        if ra != rb:
            keys = sorted(k for k in set(ra) | set(rb) if ra.get(k) != rb.get(k))
            print(f"row {i} differs in {', '.join(keys)}:")
            for k in keys[:6]:
                print(f"  {k}: {ra.get(k)!r} vs {rb.get(k)!r}")
            break
    return 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
