#!/usr/bin/env bash
# make upgrade-check: would today's newest releases break us? Installs them into a throw-away
# venv (.venv-upgrade), runs the static checks and the quick suite there, and names every
# package whose newest version differs from the lock, so a person decides what to bump.
# Exit 0: the newest versions pass (run `make lock` to adopt them); 1: they break, see above.
set -uo pipefail
cd "$(dirname "$0")/.."
PY=${PY:-python3}
VENV=.venv-upgrade
NEWEST=$VENV/newest.txt
rm -rf "$VENV"
"$PY" -m venv "$VENV" || exit 1
"$VENV/bin/pip" install -q uv || exit 1
"$VENV/bin/uv" pip compile -q --upgrade pyproject.toml requirements/build.in --extra test --extra bundle \
  --python-version 3.11 --no-header --no-annotate -o "$NEWEST" || exit 1
"$VENV/bin/pip" install -q --no-deps -r "$NEWEST" && "$VENV/bin/pip" install -q --no-deps --no-build-isolation -e . \
  || { echo "upgrade-check: the newest versions do not install"; exit 1; }

# name==version of the lock against the newest resolution
changed=$(join -t= -j1 -o 0,1.2,2.2 \
  <(grep -E '^[A-Za-z0-9_.-]+==' requirements/lock.txt | sed 's/ .*//' | sort) \
  <(grep -E '^[A-Za-z0-9_.-]+==' "$NEWEST" | sort) | awk -F= '$2 != $3 {print "  " $1 " " $2 " -> " $3}')

status=0
"$VENV/bin/ruff" check afc_studio tests benchmarks || status=1
"$VENV/bin/mypy" afc_studio/project afc_studio/engine afc_studio/evaluate afc_studio/calibrate afc_studio/study || status=1
"$VENV/bin/lint-imports" || status=1
QT_QPA_PLATFORM=offscreen "$VENV/bin/python" -m pytest -q -n auto --dist loadgroup -m "not slow" -p no:cacheprovider || status=1

if [ -n "$changed" ]; then echo "Newer than the lock:"; echo "$changed"; else echo "The lock is at the newest versions."; fi
if [ $status = 0 ]; then
  echo "upgrade-check: the newest versions pass; 'make lock' adopts them."
else
  echo "upgrade-check: the newest versions break the checks above (the suspects are the packages listed)."
fi
exit $status
