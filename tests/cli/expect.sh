#!/usr/bin/env bash
# expect.sh RC REGEX cmd args...: runs cmd, passes when it exits with RC and its output
# (stdout and stderr) matches the extended regular expression REGEX.
rc_want="$1"; regex="$2"; shift 2
out="$("$@" 2>&1)"; rc=$?
printf '%s\n' "$out"
if [ "$rc" != "$rc_want" ]; then echo "FAIL: exit code $rc, expected $rc_want"; exit 1; fi
if ! printf '%s\n' "$out" | grep -Eq -- "$regex"; then echo "FAIL: output does not match /$regex/"; exit 1; fi
echo "ok: exit $rc, output matches /$regex/"
