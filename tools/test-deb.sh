#!/usr/bin/env bash
# SPDX-License-Identifier: Apache-2.0
# The Debian package, tested as a user meets it (run as root on a Debian 12 machine, after the
# release build; tools/build-and-test.sh runs it in CI):
#   1. cpack -G DEB in the build folder → calligraphy-studio_<version>_<arch>.deb, its runtime
#      dependencies found by dpkg-shlibdeps;
#   2. apt-get install -y ./calligraphy-studio_*.deb (apt resolves those dependencies);
#   3. the installed files checked: /usr/bin/calligraphy-studio, the .desktop file
#      (desktop-file-validate), the AppStream metainfo (appstreamcli validate --no-net), the
#      icon, the man page (one section per batch command), the manual and the copyright file;
#   4. the main job from the installed binary, outside the source tree:
#        calligraphy-studio --batch run --preset quick --out /tmp/…   (RUN=quick, the default)
#      or, RUN=tiny (what CI uses: the quick preset costs ~3 CPU-minutes, more than CI's budget
#      allows beside the two builds), the same `--batch run` pipeline on two classes with one
#      evaluator epoch and six generations — every step (dataset, evaluators, verification,
#      learning, galleries, styles, OSMesa renders, report) in about half a minute;
#   5. apt-get remove, and the binary is gone.
# BUILD=… the build folder (default build/release). Exits non-zero on the first failure; the
# package is removed again whatever happens.
set -euo pipefail
cd "$(dirname "$0")/.."
build=$(realpath "${BUILD:-build/release}")
run=${RUN:-quick}
app_id=io.github.calligraphystudio.CalligraphyStudio
export DEBIAN_FRONTEND=noninteractive

fail() { echo "test-deb: FAILED: $*" >&2; exit 1; }

if dpkg-query -W -f='${Status}' calligraphy-studio 2>/dev/null | grep -q 'install ok installed'; then
  fail "calligraphy-studio is already installed here; remove it first (apt-get remove calligraphy-studio)"
fi

rm -f "$build"/calligraphy-studio_*.deb
cmake --build "$build"
(cd "$build" && cpack -G DEB >/dev/null)
debs=("$build"/calligraphy-studio_*.deb)
[[ ${#debs[@]} == 1 && -f "${debs[0]}" ]] || fail "cpack made no single calligraphy-studio_*.deb"
deb=${debs[0]}
echo "test-deb: built $(basename "$deb") ($(du -h "$deb" | cut -f1))" >&2
depends=$(dpkg-deb --field "$deb" Depends)
echo "test-deb: Depends: $depends" >&2
for library in libopencv-imgcodec libbullet libosmesa libopenblas0-pthread libqt5widgets5 libcairo2; do
  [[ "$depends" == *"$library"* ]] || fail "the package does not depend on $library"
done
if dpkg-deb --contents "$deb" | grep -E '\./usr/(include|lib/.*\.a$)'; then
  fail "the runtime package carries the engine's development files"
fi

scratch=$(mktemp -d /tmp/calligraphy-deb.XXXXXX)
cleanup() {
  apt-get remove -y -qq calligraphy-studio >/dev/null 2>&1 || true
  rm -rf "$scratch"
}
trap cleanup EXIT

cp "$deb" "$scratch/"
(cd "$scratch" && apt-get install -y -qq "./$(basename "$deb")" >/dev/null)
[[ "$(command -v calligraphy-studio)" == /usr/bin/calligraphy-studio ]] ||
  fail "calligraphy-studio is not /usr/bin/calligraphy-studio after installing"
/usr/bin/calligraphy-studio --version
/usr/bin/calligraphy-mpi --version || fail "/usr/bin/calligraphy-mpi --version failed"
desktop-file-validate "/usr/share/applications/$app_id.desktop"
appstreamcli validate --no-net "/usr/share/metainfo/$app_id.metainfo.xml" >/dev/null
[[ -s "/usr/share/icons/hicolor/scalable/apps/$app_id.svg" ]] || fail "no icon installed"
commands=$(/usr/bin/calligraphy-studio --batch --help | sed -n '/^Commands:/,/^$/p' | grep -c '^  ')
sections=$(zcat /usr/share/man/man1/calligraphy-studio.1.gz | grep -c '^\.SS')
[[ "$sections" == "$commands" ]] || fail "the man page has $sections command sections, --batch --help lists $commands"
ls /usr/share/calligraphy-studio/config/quick.json /usr/share/calligraphy-studio/translations/*.qm >/dev/null
# The manual, the copyright file (the code's licence and the data's) and the data licences.
doc=/usr/share/doc/calligraphy-studio
for file in README.md docs/README.md docs/cli.md docs/images/evolution.png copyright ARPHICPL.TXT \
            CNCHAR-LICENSE.txt; do
  [[ -s "$doc/$file" ]] || fail "the package has no $doc/$file"
done
grep -q '^License: Apache-2.0' "$doc/copyright" || fail "$doc/copyright does not name Apache-2.0"

# Outside the source tree, so nothing can come from it.
cd "$scratch"
case "$run" in
  quick) args=(--preset quick) ;;
  tiny)
    cat >tiny.json <<'JSON'
{
  "description": "tools/test-deb.sh: the whole pipeline, small",
  "classes": ["heng", "na"],
  "evaluator": {"epochs": 1},
  "verification": {"strokes_per_grade": 5},
  "learning": {"population": 6, "generations": 6, "samples": 2, "checkpoint_every": 2},
  "render": {"width": 192, "height": 108}
}
JSON
    args=(--config tiny.json) ;;
  *) fail "RUN must be quick or tiny, not '$run'" ;;
esac
start=$SECONDS
status=0
/usr/bin/calligraphy-studio --batch run "${args[@]}" --out "$scratch/run" 2>"$scratch/run.log" || status=$?
if ((status != 0)); then
  tail -20 "$scratch/run.log" >&2
  fail "--batch run ${args[*]} from /usr/bin exited $status"
fi
for file in report.html summary.json; do
  [[ -s "$scratch/run/$file" ]] || fail "the run wrote no $file"
done
echo "test-deb: --batch run ${args[*]} from /usr/bin: $((SECONDS - start)) s, $(find "$scratch/run" -type f | wc -l) files" >&2
cd /

apt-get remove -y -qq calligraphy-studio >/dev/null
[[ ! -e /usr/bin/calligraphy-studio ]] || fail "/usr/bin/calligraphy-studio is still there after apt-get remove"
echo "test-deb: the package built, installed, ran and was removed" >&2
