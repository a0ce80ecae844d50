# Sourced by the gdb session tests: start_vp_gdb SECONDS ARGS... runs `VP run ARGS --gdb 0` in
# the background (stdout and stderr in $dir/vp.out, $dir/vp.err), waits for its gdb server and
# sets vpid and port; exits the test with FAIL when the server does not come up. Needs $vp and
# $dir.
start_vp_gdb() {
  local limit="$1"; shift
  timeout -k 2 "$limit" "$vp" run "$@" --gdb 0 >"$dir/vp.out" 2>"$dir/vp.err" &
  vpid=$!
  port=""
  for _ in $(seq 1 100); do
    port="$(grep -oE 'listening on 127\.0\.0\.1:[0-9]+' "$dir/vp.err" | grep -oE '[0-9]+$' || true)"
    [ -n "$port" ] && break
    sleep 0.1
  done
  [ -n "$port" ] || { echo "FAIL: the VP did not start its gdb server"; cat "$dir/vp.err"; exit 1; }
}
