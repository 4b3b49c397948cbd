#!/usr/bin/env bash
# Exports shipped clips with kinema-cli convert (GLB and .gltf) and checks each
# file with a client other tools read glTF with.
#   run-clients.sh web KINEMA_CLI OUT_DIR CLIP.bvh...      the Khronos validator and three.js (check.mjs)
#   run-clients.sh blender KINEMA_CLI OUT_DIR CLIP.bvh...  Blender's importer (blender_check.py), GLB only
# Exit 0 when every check holds, 1 when one fails, 77 (ctest's skip code here)
# when the client is not installed. Under CI (CI=true) a missing web client is
# a failure, not a skip: tools/dev installs node and the packages. Blender is
# optional everywhere; its test says it was skipped.
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
mode=$1 cli=$2 out=$3
shift 3
mkdir -p "$out"

missing() {
    echo "run-clients.sh: $1" >&2
    if [[ $mode == web && ${CI:-} == true ]]; then
        echo "run-clients.sh: CI=true: the glTF web clients must be installed (tools/dev deps does it)" >&2
        exit 1
    fi
    echo "run-clients.sh: SKIPPED: $1" >&2
    exit 77
}

case $mode in
web)
    command -v node >/dev/null || missing "node is not on PATH (Debian: apt-get install nodejs npm)"
    for package in gltf-validator three; do
        [[ -f $here/node_modules/$package/package.json ]] ||
            missing "the npm package $package is missing in $here/node_modules (run: npm ci --prefix $here)"
    done
    formats=(glb gltf)
    ;;
blender)
    command -v blender >/dev/null || missing "blender is not on PATH (Debian: apt-get install blender)"
    formats=(glb)
    ;;
*)
    echo "usage: run-clients.sh web|blender KINEMA_CLI OUT_DIR CLIP.bvh..." >&2
    exit 64
    ;;
esac

status=0
for clip in "$@"; do
    name=$(basename "$clip" .bvh)
    for format in "${formats[@]}"; do
        file=$out/$name.$format
        rm -f "$file" "$out/$name.bin"
        "$cli" convert "$clip" "$file"
        if [[ $mode == web ]]; then
            node "$here/check.mjs" "$clip" "$file" || status=1
        else
            # Blender prints its own start-up lines; the script's go to stdout
            # prefixed "blender_check:" and its verdict is the exit code.
            blender -b --factory-startup --python-exit-code 1 --python "$here/blender_check.py" -- "$clip" "$file" ||
                status=1
        fi
    done
done
exit $status
