#!/usr/bin/env bash
# The OpenAPI document's checks.
#   tests/contract/run.sh lint                  lint ../../openapi.yaml with Redocly CLI
#   tests/contract/run.sh test SERVER_BINARY    contract test of the real server against it
# Installs the pinned npm packages (package-lock.json) on first use.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
# The binary's path is taken relative to where the script was called from.
[[ "${1:-}" == test && $# -eq 2 ]] && binary="$(realpath -e "$2" 2>/dev/null || true)"
cd "$here"

usage() {
  echo "usage: $0 lint | test SERVER_BINARY" >&2
  exit 2
}

# Redocly CLI: no telemetry, no update check (the machines reach no server but
# the package registries).
export REDOCLY_TELEMETRY=off REDOCLY_SUPPRESS_UPDATE_NOTICE=true NO_UPDATE_NOTIFIER=1

install() {
  if [[ ! -d node_modules/@redocly/cli || ! -d node_modules/ajv || ! -d node_modules/ajv-formats || ! -d node_modules/yaml ||
        package-lock.json -nt node_modules/.package-lock.json ]]; then
    npm ci --no-audit --no-fund --loglevel=error
  fi
}

case "${1:-}" in
  lint)
    install
    npx --no-install redocly lint ../../openapi.yaml --config redocly.yaml
    ;;
  test)
    [[ $# -eq 2 ]] || usage
    [[ -n "${binary:-}" && -x "$binary" ]] || { echo "$0: $2 is not an executable" >&2; exit 2; }
    install
    # The test stops its servers itself; this trap catches any it left behind
    # (a crash, a timeout), by the pids it recorded.
    pidfile="$(mktemp)"
    cleanup() {
      while read -r pid; do
        [[ -n "$pid" ]] && kill -0 "$pid" 2>/dev/null && kill -KILL "$pid" 2>/dev/null || true
      done < "$pidfile"
      rm -f "$pidfile"
    }
    trap cleanup EXIT
    MILSTOL_SERVER_BINARY="$binary" MILSTOL_CONTRACT_PIDFILE="$pidfile" \
      node --test --test-reporter=tap --test-timeout=120000 contract.test.mjs
    ;;
  *)
    usage
    ;;
esac
