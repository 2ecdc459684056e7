#!/usr/bin/env bash
# Bad files: an unreadable file, a directory given as a file, a URDF whose chain has more joints
# than the fixed capacity (16), a missing URDF: every binary exits non-zero with a message
# naming the file, before anything starts (no state is ever published).
# All functional (plain checks, no timing): exit codes, messages, nothing published.
source "$(dirname "$0")/lib.sh"
url=$(url_for "$1")
good=$SRC/scenarios/puma7_artificial.yaml
mk() { sed -e "s#\.\./models/puma7.urdf#$2#" "$good" > "$work/$1.yaml"; echo "$work/$1.yaml"; }
# A 17-joint chain.
{
  echo "<robot name='long'><link name='base_link'/>"
  for i in $(seq 17); do
    echo "<link name='l$i'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link>"
    p=$([ "$i" -eq 1 ] && echo base_link || echo "l$((i-1))")
    echo "<joint name='j$i' type='revolute'><parent link='$p'/><child link='l$i'/><axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='1' velocity='1'/></joint>"
  done
  echo "<link name='ee_link'/><joint name='ee' type='fixed'><parent link='l17'/><child link='ee_link'/></joint></robot>"
} > "$work/long.urdf"
mkdir -p "$work/a_directory.urdf"
cases=(
  "$(mk too_many_joints "$work/long.urdf")|$work/long.urdf|more than 16 movable joints"
  "$(mk urdf_is_directory "$work/a_directory.urdf")|$work/a_directory.urdf|is a directory"
  "$(mk urdf_missing "$work/none.urdf")|$work/none.urdf|cannot open"
  "$work|$work|is a directory"
)
# Unreadable: root reads anything, so drop to 'nobody' for this case where setpriv exists.
cp "$good" "$work/unreadable.yaml"; chmod 000 "$work/unreadable.yaml"
as_nobody=()
if [ "$(id -u)" -eq 0 ] && command -v setpriv > /dev/null; then
  as_nobody=(setpriv --reuid=65534 --regid=65534 --clear-groups)
  chmod o+rx "$work"
  cases+=("$work/unreadable.yaml|$work/unreadable.yaml|cannot open")
elif [ "$(id -u)" -ne 0 ]; then
  cases+=("$work/unreadable.yaml|$work/unreadable.yaml|cannot open")
else
  echo "note: no setpriv: the unreadable-file case is skipped (root reads every file)"
fi
# Nothing may start: a logger on this URL must see no state.
start_logger "$url"
for c in "${cases[@]}"; do
  IFS='|' read -r scen name want <<< "$c"
  run=()
  [ "$scen" = "$work/unreadable.yaml" ] && run=("${as_nobody[@]}")
  for b in plant/augtask-plant controller/augtask-controller render/augtask-render controller/augtask-offline; do
    args=(--scenario "$scen")
    [ "$b" = controller/augtask-offline ] || args+=(--lcm-url "$url")
    if out=$("${run[@]}" "$BUILD/$b" "${args[@]}" 2>&1 < /dev/null); then
      fail "$b accepted $scen"
    fi
    grep -qF -- "$name" <<< "$out" || fail "$b: message does not name $name: $out"
    grep -qF -- "$want" <<< "$out" || fail "$b: message lacks '$want': $out"
  done
  echo "ok ($(basename "$scen")): $(head -1 <<< "$out")"
done
stop_logger
[ ! -s "$work/log.lcm" ] || [ "$(stat -c %s "$work/log.lcm")" -eq 0 ] || fail "something was published"
echo "nothing was published on $url"
