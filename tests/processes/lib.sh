# Helpers for the process tests (sourced). Each test passes its own LCM port so that
# ctest -j2 never cross-talks.
set -euo pipefail
SRC=${AUGTASK_SOURCE_DIR:?}
BUILD=${AUGTASK_BUILD:?}
export AUGTASK_BUILD=$BUILD
PY=/usr/bin/python3
work=$(mktemp -d /tmp/augtask-test.XXXXXX)
trap 'kill $(jobs -p) 2>/dev/null || true; [ -n "${KEEP_WORK:-}" ] || rm -rf "$work"' EXIT
url_for() { echo "udpm://239.255.76.67:$1?ttl=0"; }
fail() { echo "FAIL: $*" >&2; exit 1; }
