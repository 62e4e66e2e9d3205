#!/usr/bin/env bash
# The README's screenshot of the 3D viewer (docs/viewer.md): runs the browser test viewer.industrial_goal1 (the
# main job's goal1 plan, scripts/run.sh's options, drawn in headless Chromium at frame 3000) in the Release tree
# and copies the screenshot it took to docs/images/viewer_industrial.png. The test checks the page first (no
# JavaScript error, its counts against the plan's JSON, not blank), so only a page that passed is copied.
#
# Usage: bash scripts/viewer_screenshot.sh   (after scripts/run.sh or scripts/test.sh built build/release)
set -euo pipefail
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$ROOT"
bash scripts/setup.sh
source scripts/build_common.sh
mrmha_configure build/release -DCMAKE_BUILD_TYPE=Release
cmake --build build/release -j"${JOBS:-2}" --target mrmha_cli >/dev/null
(cd build/release && ctest -R '^viewer\.industrial_goal1$' --output-on-failure)
shot=build/release/tests/viewer/industrial_goal1.png
[[ -f $shot ]] || { echo "viewer_screenshot.sh: no screenshot (was the test skipped: no Chromium?)" >&2; exit 1; }
mkdir -p docs/images
cp "$shot" docs/images/viewer_industrial.png
echo "docs/images/viewer_industrial.png ($(stat -c %s docs/images/viewer_industrial.png) bytes)"
