#!/usr/bin/env bash
# Runs glint's whole test suite on a fresh Debian 12 machine: installs the external oracles the
# tests use (glslangValidator, spirv-val, spirv-dis) and the Mesa software drivers when they are
# missing, then runs `cargo test --workspace`. A test that needs a tool (glslangValidator,
# spirv-val, spirv-dis, naga, tint) or a wgpu adapter that is missing shows as ignored in the
# summary, with the reason printed above it (glint-testkit); with CI=true it fails instead.
set -euo pipefail
cd "$(dirname "$0")/.."
export PATH="$HOME/.cargo/bin:$PATH"

# spirv-cross checks the MSL and HLSL targets' slots, chromium draws the GLSL ES 300 target
# with WebGL2 (tests/targets.rs, crates/glint-runtime/tests/webgl2.rs), neovim is the real
# client of `glint lsp` (tests/editor.rs).
packages="glslang-tools spirv-tools spirv-cross chromium neovim libvulkan1 mesa-vulkan-drivers libegl1 libegl-mesa0 libgl1-mesa-dri"
missing=0
for t in glslangValidator spirv-val spirv-dis spirv-cross chromium nvim; do
    command -v "$t" >/dev/null || missing=1
done
if [ "$missing" = 1 ]; then
    if [ "$(id -u)" = 0 ] && command -v apt-get >/dev/null; then
        echo "test.sh: installing $packages"
        apt-get update -qq
        # shellcheck disable=SC2086
        DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $packages >/dev/null
    else
        echo "test.sh: glslangValidator, spirv-val, spirv-cross, chromium or nvim missing and cannot install them (need root and apt-get); the tests that need them show as ignored" >&2
    fi
fi

# The playground's test (crates/glint-wasm/tests/page.rs) builds glint for WebAssembly and
# runs wasm-bindgen's CLI, which must be the version the workspace pins.
if command -v rustup >/dev/null && ! rustup target list --installed | grep -q '^wasm32-unknown-unknown$'; then
    rustup target add wasm32-unknown-unknown
fi
wasm_bindgen=$(sed -n 's/^wasm-bindgen = "=\(.*\)"$/\1/p' Cargo.toml)
if [ "$(wasm-bindgen --version 2>/dev/null | cut -d' ' -f2)" != "$wasm_bindgen" ]; then
    echo "test.sh: installing wasm-bindgen-cli $wasm_bindgen"
    # Without --locked only where a registry mirror lacks a version the CLI's lock file names.
    cargo install wasm-bindgen-cli --version "=$wasm_bindgen" --locked ||
        cargo install wasm-bindgen-cli --version "=$wasm_bindgen"
fi

# Mesa's device-select layer complains without a session; it changes nothing here.
export NODEVICE_SELECT=1
cargo test --workspace "$@"
