#!/bin/sh
# expect_failure.sh PATTERN COMMAND...: passes when COMMAND exits non-zero and its output
# matches the extended regular expression PATTERN.
pattern=$1
shift
out=$("$@" 2>&1)
status=$?
if [ "$status" -eq 0 ]; then
  echo "expected failure, but the command succeeded:"; echo "$out"; exit 1
fi
if ! printf '%s\n' "$out" | grep -Eq -e "$pattern"; then
  echo "exit status $status, but the output does not match: $pattern"; echo "$out"; exit 1
fi
echo "failed as expected (status $status): $(printf '%s\n' "$out" | grep -E -e "$pattern" | head -1)"
