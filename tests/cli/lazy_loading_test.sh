#!/usr/bin/env bash
# Which shared libraries each command loads (issues 11, 20): the commands that draw nothing
# (--version, --help, simulate, modes, tune, map's runs) must not load EGL, OSMesa (LLVM),
# FFmpeg or a drawing module; frame and map's map.png load stickslip-render.so and one GL back
# end (EGL by default, OSMesa with STICKSLIP_GL=osmesa; never both) but no FFmpeg; video loads
# stickslip-video.so, a GL back end and FFmpeg (which shows the check below sees them). Also: a
# copy of the executable without its modules fails clearly (exit 1) in the drawing commands
# and still runs the others, and `cmake --install` gives a tree whose executable finds its
# own modules.
#
#     tests/cli/lazy_loading_test.sh STICKSLIP_BINARY SOURCE_DIR BUILD_DIR [CMAKE]
# The dynamic loader's own log (LD_DEBUG=libs) names every library it maps, dlopen too.
set -uo pipefail
bin=$1 src=$2 build=$3 cmake=${4:-cmake}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
gl='libOSMesa|libEGL|libOpenGL|libGLdispatch|libglapi|swrast_dri|libLLVM'
heavy="$gl"'|libavcodec|libavformat|libswscale|stickslip-render\.so|stickslip-video\.so'
ffmpeg='libavcodec|libavformat|libswscale|stickslip-video\.so'
# The back end a drawing command is expected to load: EGL (auto; on llvmpipe, Mesa's
# swrast_dri.so) unless this build has OSMesa alone, or STICKSLIP_GL=osmesa asks for it.
if "$bin" gl-info 2>/dev/null | grep -q '^back end *OSMesa'; then
    backend=libOSMesa other=libEGL
else
    backend=libEGL other=libOSMesa
fi

# A map of two short runs, and its scenario.
cat >"$work/tiny.json" <<'EOF'
{ "name": "tiny", "title": "Lazy loading test", "duration_s": 2, "metrics": { "window_s": 1 },
  "drive": { "omega_ref": 9.32 },
  "controllers": { "pid": { "K_p": 637, "K_i": 1880, "K_d": 1, "N": 20 } } }
EOF
cat >"$work/tiny-map.json" <<'EOF'
{ "title": "Lazy loading test map", "scenario": "tiny.json", "controllers": ["pid"],
  "axes": [ { "key": "gain_scale", "from": 0.5, "to": 2, "count": 2 } ] }
EOF

# run WHAT EXPECTED_CODE ARGS...: runs BIN ARGS with the loader's log in $work/log.
run() {
    local what=$1 code=$2
    shift 2
    LD_DEBUG=libs LD_DEBUG_OUTPUT="$work/ld" "$@" >"$work/out" 2>&1
    local got=$?
    cat "$work/ld".* >"$work/log" 2>/dev/null
    rm -f "$work/ld".*
    [ "$got" = "$code" ] || { fail "$what: exit $got, expected $code"; sed 's/^/    /' "$work/out" | head -20; }
}
loads_nothing_heavy() {
    run "$@"
    if grep -Eq "$heavy" "$work/log"; then
        fail "$1 loaded: $(grep -Eo "$heavy[^ ]*" "$work/log" | sort -u | tr '\n' ' ')"
    else
        echo "ok: $1 loads no EGL, OSMesa/LLVM, FFmpeg or drawing module ($(grep -c 'calling init' "$work/log") libraries initialised)"
    fi
}
# loads_render / loads_video WHAT CODE ARGS...: the libraries seen, so the checks above could
# see them; one GL back end ($backend), not the other ($other).
one_backend() {
    grep -q "$backend" "$work/log" || fail "$1 did not load $backend"
    grep -q "$other" "$work/log" && fail "$1 loaded $other too: $(grep -Eo "$other[^ ]*" "$work/log" | sort -u | tr '\n' ' ')"
}
loads_render() {
    run "$@"
    grep -q stickslip-render.so "$work/log" || fail "$1 did not load stickslip-render.so"
    one_backend "$1"
    if grep -Eq "$ffmpeg" "$work/log"; then
        fail "$1 loaded: $(grep -Eo "$ffmpeg[^ ]*" "$work/log" | sort -u | tr '\n' ' ')"
    else
        echo "ok: $1 loads $backend (not $other) and stickslip-render.so, no FFmpeg"
    fi
}
loads_video() {
    run "$@"
    for lib in libavcodec stickslip-video.so; do grep -q "$lib" "$work/log" || fail "$1 did not load $lib"; done
    one_backend "$1"
    echo "ok: $1 loads $backend (not $other), FFmpeg and stickslip-video.so"
}

loads_nothing_heavy "--version" 0 "$bin" --version
loads_nothing_heavy "--help" 0 "$bin" --help
loads_nothing_heavy "frame --help" 0 "$bin" frame --help
loads_nothing_heavy "gl-info --help" 0 "$bin" gl-info --help
loads_nothing_heavy "frame with a bad --gl" 2 "$bin" frame "$work/tiny.json" --time 1 --out "$work/f.png" --gl glx
loads_nothing_heavy "video with a bad flag" 2 "$bin" video "$work/tiny.json" --out "$work/v.mp4" --frobnicate
loads_nothing_heavy "simulate" 0 "$bin" simulate "$src/scenarios/nominal.json"
loads_nothing_heavy "simulate --json" 0 "$bin" simulate "$work/tiny.json" --json "$work/r.json"
loads_nothing_heavy "modes" 0 "$bin" modes "$src/scenarios/string-nominal.json"
loads_nothing_heavy "modes --json" 0 "$bin" modes "$src/scenarios/nominal.json" --json
loads_nothing_heavy "tune" 0 "$bin" tune "$work/tiny.json" --controller pid --budget 10 --out "$work/g.json"
loads_nothing_heavy "map --shard (the runs of a map)" 0 "$bin" map "$work/tiny-map.json" --out "$work/shards" --shard 0/1
loads_nothing_heavy "map --slurm-script" 0 "$bin" map "$work/tiny-map.json" --out "$work/slurm" --slurm-script
loads_render "map (draws map.png)" 0 "$bin" map "$work/tiny-map.json" --out "$work/map"
[ -s "$work/map/map.png" ] || fail "map wrote no map.png"
loads_render "frame" 0 "$bin" frame "$work/tiny.json" --time 1 --out "$work/f.png" --size 320x180
[ -s "$work/f.png" ] || fail "frame wrote no f.png"
loads_render "gl-info" 0 "$bin" gl-info
# The other back end, asked for: it alone is loaded.
if "$bin" gl-info --gl osmesa >/dev/null 2>&1 && "$bin" gl-info --gl egl >/dev/null 2>&1; then
    saved="$backend $other"
    if [ "$backend" = libEGL ]; then backend=libOSMesa other=libEGL; else backend=libEGL other=libOSMesa; fi
    loads_render "frame, the other back end" 0 env STICKSLIP_GL=$([ "$backend" = libEGL ] && echo egl || echo osmesa) \
        "$bin" frame "$work/tiny.json" --time 1 --out "$work/f2.png" --size 320x180
    read -r backend other <<<"$saved"
fi
loads_video "video" 0 "$bin" video "$work/tiny.json" --out "$work/v.mp4" --size 128x72 --fps 5 --preset ultrafast
[ -s "$work/v.mp4" ] || fail "video wrote no v.mp4"

# Without its modules: the drawing commands fail with exit 1 and say so; the others work.
mkdir -p "$work/alone"
cp "$bin" "$work/alone/stickslip"
alone=$work/alone/stickslip
run "frame without the module" 1 "$alone" frame "$work/tiny.json" --time 1 --out "$work/alone/f.png"
grep -q "drawing module stickslip-render.so is missing" "$work/out" || fail "frame without the module: $(cat "$work/out")"
echo "ok: frame without the module: $(cat "$work/out")"
grep -Eq "terminate called|Segmentation" "$work/out" && fail "frame without the module crashed"
[ -e "$work/alone/f.png" ] && fail "frame without the module wrote f.png"
run "video without the module" 1 "$alone" video "$work/tiny.json" --out "$work/alone/v.mp4"
grep -q "drawing module stickslip-video.so is missing" "$work/out" || fail "video without the module: $(cat "$work/out")"
[ -e "$work/alone/v.mp4" ] && fail "video without the module wrote v.mp4"
run "map without the module" 1 "$alone" map "$work/tiny-map.json" --out "$work/alone/map"
grep -q "is missing" "$work/out" || fail "map without the module: $(cat "$work/out")"
[ -e "$work/alone/map" ] && fail "map without the module created its folder"
: >"$work/alone/stickslip-render.so"  # not a shared object
run "frame with a broken module" 1 "$alone" frame "$work/tiny.json" --time 1 --out "$work/alone/f.png"
grep -q "cannot load the drawing module" "$work/out" || fail "frame with a broken module: $(cat "$work/out")"
echo "ok: frame with a broken module: $(cat "$work/out")"
rm "$work/alone/stickslip-render.so"
loads_nothing_heavy "simulate without the module" 0 "$alone" simulate "$work/tiny.json"

# Installed: bin/stickslip finds lib*/stickslip/stickslip-*.so, not the build tree's.
if "$cmake" --install "$build" --prefix "$work/prefix" >"$work/install.log" 2>&1; then
    installed=$work/prefix/bin/stickslip
    loads_render "installed frame" 0 "$installed" frame "$work/tiny.json" --time 1 --out "$work/g.png" --size 320x180
    grep -q "$work/prefix/lib[^ ]*/stickslip/stickslip-render.so" "$work/log" ||
        fail "installed frame did not load the installed module: $(grep -o '[^ ]*stickslip-render.so' "$work/log" | sort -u)"
    cmp -s "$work/f.png" "$work/g.png" || fail "installed frame: not the same bytes as the build tree's"
    loads_video "installed video" 0 "$installed" video "$work/tiny.json" --out "$work/w.mp4" --size 128x72 --fps 5 --preset ultrafast
    grep -q "$work/prefix/lib[^ ]*/stickslip/stickslip-video.so" "$work/log" ||
        fail "installed video did not load the installed module: $(grep -o '[^ ]*stickslip-video.so' "$work/log" | sort -u)"
    cmp -s "$work/v.mp4" "$work/w.mp4" || fail "installed video: not the same bytes as the build tree's"
    loads_nothing_heavy "installed simulate" 0 "$installed" simulate "$src/scenarios/nominal.json"
else
    fail "cmake --install: $(tail -3 "$work/install.log")"
fi

[ "$failures" = 0 ] && echo "all passed" || echo "$failures failed"
exit $((failures > 0))
