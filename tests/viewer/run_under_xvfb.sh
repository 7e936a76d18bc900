#!/usr/bin/env bash
# Runs a test under a virtual X display of its own (gbr view needs a display; PLATFORM.md).
# xvfb-run -a picks a free display number and stops the Xvfb server when the test exits, so
# nothing is left running. Exit 77 (CTest: skipped) when xvfb-run is not installed.
if ! command -v xvfb-run >/dev/null 2>&1; then
    echo "skipped: xvfb-run not installed (packages xvfb, xauth; scripts/install-deps.sh)"
    exit 77
fi
exec xvfb-run -a -s "-screen 0 1280x1024x24" "$@"
