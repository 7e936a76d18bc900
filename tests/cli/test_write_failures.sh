# SPEC 1 under failure: every writer (render PNG and EXR, dump, reference, --stats) exits 1
# with a message naming the output when the disk is full or the folder is read-only, leaves
# an existing output byte-identical and no temporary behind; a process killed mid-write
# leaves the old output untouched too. Needs mount(8) for a tiny tmpfs (root in a container
# that allows it); without it those checks are skipped and the script exits 77 at the end
# unless the other checks failed.
source "$(dirname "$0")/lib.sh" "$@"

MOUNTS=()
cleanup() {
    for m in "${MOUNTS[@]}"; do umount "$m" 2>/dev/null; done
    rm -rf "$WORK"
}
trap cleanup EXIT

SCENE="$SOURCE_DIR/scenes/point.json"
SKIPPED=0

# precious FILE: an existing output whose bytes must survive.
precious() { printf 'precious %s' "$1" > "$1"; }
untouched() { [[ "$(cat "$1")" == "precious $1" ]]; }

# check_failed_write WHAT FILE: after a failed write, FILE is untouched and its folder holds no
# temporary; stderr names FILE.
check_failed_write() {
    local what="$1" file="$2" folder
    folder="$(dirname "$2")"
    untouched "$file" && pass "$what: old output untouched" || fail "$what: old output changed"
    local temps
    temps=$(find "$folder" -maxdepth 1 -name '.*.tmp-*' | wc -l)
    [[ "$temps" == 0 ]] && pass "$what: no temporary left" || fail "$what: $temps temporaries left"
    expect_stderr "$(basename "$file")" "$what: the message names the output"
}

# Every writer, into FOLDER (which already holds precious out.png, out.exr, dump.exr, ref.exr
# and stats.json), expecting exit 1 and the reason (grep -E) on stderr.
writers_fail_into() {
    local folder="$1" reason="$2" label="$3"
    expect_exit 1 "$label: render PNG" -- "$GBR" render "$SCENE" --size 96x64 -o "$folder/out.png"
    expect_stderr "$reason" "$label: render PNG gives the reason"
    check_failed_write "$label: render PNG" "$folder/out.png"

    expect_exit 1 "$label: render EXR" -- "$GBR" render "$SCENE" --size 96x64 -o "$folder/out.exr"
    check_failed_write "$label: render EXR" "$folder/out.exr"

    expect_exit 1 "$label: dump" -- "$GBR" dump "$SCENE" --size 96x64 -o "$folder/dump.exr"
    check_failed_write "$label: dump" "$folder/dump.exr"

    expect_exit 1 "$label: reference" -- "$GBR" reference "$SCENE" --size 48x32 -q -o "$folder/ref.exr"
    check_failed_write "$label: reference" "$folder/ref.exr"

    expect_exit 1 "$label: --stats" -- "$GBR" render "$SCENE" --size 32x32 -o "$WORK/stats-image.png" \
        --stats "$folder/stats.json"
    check_failed_write "$label: --stats" "$folder/stats.json"
}

# A folder that does not exist: nothing to create the temporary in.
expect_exit 1 "output folder missing" -- "$GBR" render "$SCENE" --size 32x32 -o "$WORK/none/out.png"
expect_stderr "none/out.png" "missing folder: the message names the output"

mount_tmpfs() {  # mount_tmpfs DIR OPTIONS
    mkdir -p "$1"
    mount -t tmpfs -o "$2" gbr-test "$1" 2>/dev/null || return 1
    MOUNTS+=("$1")
}

# Disk full: a 64 KiB tmpfs. The precious files use a few KiB, a filler takes the rest,
# and every output here (even --stats, about 1 KiB) then fails at some write or at fsync.
FULL="$WORK/full"
if mount_tmpfs "$FULL" size=64k; then
    for f in out.png out.exr dump.exr ref.exr stats.json; do precious "$FULL/$f"; done
    head -c $((64 * 1024)) /dev/zero > "$FULL/filler" 2>/dev/null
    free_kib=$(df -k --output=avail "$FULL" | tail -1 | tr -d ' ')
    [[ "$free_kib" -lt 8 ]] && pass "disk full: $free_kib KiB left" || fail "disk full: $free_kib KiB left"
    writers_fail_into "$FULL" "No space left on device" "disk full"
else
    echo "skip: cannot mount a tmpfs (disk-full checks need mount permission)"
    SKIPPED=1
fi

# Read-only folder: permissions do not stop root, so as root a read-only tmpfs stands in.
RO="$WORK/readonly"
if [[ "$(id -u)" != 0 ]]; then
    mkdir -p "$RO"
    for f in out.png out.exr dump.exr ref.exr stats.json; do precious "$RO/$f"; done
    chmod 555 "$RO"
    writers_fail_into "$RO" "no permission to create files" "read-only folder"
    chmod 755 "$RO"
elif mount_tmpfs "$RO" size=64k; then
    for f in out.png out.exr dump.exr ref.exr stats.json; do precious "$RO/$f"; done
    if mount -o remount,ro "$RO" 2>/dev/null; then
        writers_fail_into "$RO" "read-only file system" "read-only folder"
    else
        echo "skip: cannot remount the tmpfs read-only"
        SKIPPED=1
    fi
else
    echo "skip: cannot mount a tmpfs for the read-only folder"
    SKIPPED=1
fi

# Killed mid-write: SIGKILL a reference render (a) while it renders and (b) once its temporary
# exists, i.e. while the EXR is being written. Either way the old output keeps its bytes; only
# the killed process's own temporary (".ref.exr.tmp-PID-...") may remain, no cleanup being
# possible after SIGKILL.
KILLED="$WORK/killed"
mkdir -p "$KILLED"
kill_reference() {  # kill_reference WHEN(render|write)
    precious "$KILLED/ref.exr"
    # 1024x768 of the point scene: a few seconds of rendering, then a ~30 MiB EXR to write.
    "$GBR" reference "$SCENE" --size 1024x768 -q -o "$KILLED/ref.exr" 2>/dev/null &
    local pid=$! waited=0
    if [[ "$1" == render ]]; then
        sleep 0.5
    else
        # Poll for the temporary: it exists from the first byte written to the rename.
        while ! compgen -G "$KILLED/.ref.exr.tmp-$pid-*" >/dev/null && ((waited < 6000)); do
            kill -0 "$pid" 2>/dev/null || break
            sleep 0.01
            waited=$((waited + 1))
        done
    fi
    kill -KILL "$pid" 2>/dev/null
    wait "$pid" 2>/dev/null
    local status=$?
    [[ "$status" == 137 ]] && pass "killed during $1 (status 137)" ||
        fail "killed during $1: status $status (the reference finished before the kill?)"
    untouched "$KILLED/ref.exr" && pass "killed during $1: old output untouched" ||
        fail "killed during $1: old output changed"
    local others
    others=$(find "$KILLED" -mindepth 1 ! -name ref.exr ! -name ".ref.exr.tmp-$pid-*" | wc -l)
    [[ "$others" == 0 ]] && pass "killed during $1: nothing else written" ||
        fail "killed during $1: $others unexpected files"
    if [[ "$1" == write ]]; then
        compgen -G "$KILLED/.ref.exr.tmp-$pid-*" >/dev/null && pass "the kill hit the write" ||
            fail "no temporary seen: the kill did not hit the write"
    fi
    rm -f "$KILLED"/.ref.exr.tmp-*
}
kill_reference render
kill_reference write

if ((FAILURES == 0 && SKIPPED)); then echo "some checks skipped"; exit 77; fi
finish
