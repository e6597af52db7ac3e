#!/bin/sh
# Runs `$PVPYTHON "$@" --connect cs://localhost:<port>` against a pvserver of its own
# ($PVSERVER), for the client-server test (RunHatchedSurface.cmake runs this script in
# place of pvbatch). The server ends when its client disconnects; if it has not, it is
# stopped by its process id.
set -u
port=$((20000 + $$ % 20000))
log="${TMPDIR:-/tmp}/with-pvserver-$$.log"
"$PVSERVER" --server-port="$port" > "$log" 2>&1 &
server=$!
tries=0
until grep -q "Accepting connection" "$log"; do
  tries=$((tries + 1))
  if [ "$tries" -gt 600 ] || ! kill -0 "$server" 2> /dev/null; then
    echo "with-pvserver: pvserver did not start:" >&2
    cat "$log" >&2
    kill "$server" 2> /dev/null
    rm -f "$log"
    exit 1
  fi
  sleep 0.1
done
"$PVPYTHON" "$@" --connect "cs://localhost:$port"
result=$?
sleep 1
kill "$server" 2> /dev/null
wait "$server" 2> /dev/null
rm -f "$log"
exit "$result"
