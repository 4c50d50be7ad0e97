#!/usr/bin/env bash
# Refresh the vendored three.js used by the browser viewer (service/web/static/viewer.js).
#
#     scripts/vendor_three.sh [VERSION]        # default: the version pinned below
#
# Downloads the npm tarball with `npm pack` (needs node/npm and the npm registry), checks its
# integrity against the registry's published sha512 (npm pack does this), and copies into
# service/web/static/vendor/three/:
#   three.module.min.js (+ three.core.min.js for three >= 0.172, which it imports relatively),
#   OrbitControls.js (imports from the bare specifier 'three', resolved by the page's import map),
#   LICENSE.
# Then update the version in service/web/static/vendor/README.md.
set -euo pipefail
VERSION=${1:-0.170.0}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DEST="$ROOT/service/web/static/vendor/three"
source "$ROOT/scripts/_npm_pack.sh"
npm_unpack three "$VERSION" "$DEST"
cp package/build/three.module.min.js "$DEST/"
if [ -f package/build/three.core.min.js ]; then
  cp package/build/three.core.min.js "$DEST/"
fi
cp package/examples/jsm/controls/OrbitControls.js "$DEST/"
cp package/LICENSE "$DEST/LICENSE"
# OrbitControls must only import the bare 'three' (mapped by the import map), nothing relative.
if grep -E "^import .* from '\.{1,2}/" "$DEST/OrbitControls.js"; then
  echo "OrbitControls.js has relative imports: copy them too" >&2
  exit 1
fi
echo "three@$VERSION ($(sha256sum "$TGZ" | cut -d' ' -f1) $TGZ) -> $DEST"
ls -l "$DEST"
