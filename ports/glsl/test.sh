#!/usr/bin/env bash
# Runs the GLSL kernels against vectors/rayhit-vectors.json in headless Chromium (SwiftShader).
set -euo pipefail
cd "$(dirname "$0")/../.."
exec node ports/glsl/test/run.mjs "$@"
