#!/bin/sh
# Runs one headless-Chromium test of `fewgrasp serve`, or exits 77 (ctest: skipped) saying why
# it cannot run here.   run_browser_test.sh NAME FEWGRASP_PROGRAM DATASET OUT_FOLDER
here=$(cd "$(dirname "$0")" && pwd)
name=$1
chromium=${FEWGRASP_CHROMIUM:-$(command -v chromium || command -v chromium-headless-shell || true)}
if ! command -v node >/dev/null; then echo "skipped: node is not installed (apt-get install nodejs)"; exit 77; fi
if [ -z "$chromium" ]; then echo "skipped: chromium is not installed (apt-get install chromium)"; exit 77; fi
if [ ! -d "$here/node_modules/puppeteer-core" ]; then
  echo "skipped: puppeteer-core is not installed (run: cd tests/serve/browser && npm ci)"; exit 77
fi
export FEWGRASP_CHROMIUM="$chromium"
exec nice -n 10 node "$here/$name.test.mjs" "$2" "$3" "$4"
