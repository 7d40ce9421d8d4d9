# Sourced by the CI scripts: phase NAME COMMAND... runs it, prints "$CI_NAME: NAME: seconds" and
# returns its status (explicitly: set -e does not act inside a function called on the left of ||).
phase() {
  local name=$1 t0=$SECONDS rc=0
  shift
  "$@" || rc=$?
  echo "$CI_NAME: $name: $((SECONDS - t0)) s"
  return $rc
}
quiet() { "$@" >/dev/null; }
