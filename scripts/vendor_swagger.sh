#!/usr/bin/env bash
# Refresh the vendored Swagger UI served at /docs (service/web/docs.html), so the API docs work
# offline and under a strict Content-Security-Policy (no CDN).
#
#     scripts/vendor_swagger.sh [VERSION]      # default: the version pinned below
#
# Downloads the npm tarball of swagger-ui-dist with `npm pack` (which checks the registry's
# sha512 integrity) and copies swagger-ui-bundle.js, swagger-ui.css, favicon-32x32.png and
# LICENSE into service/web/static/vendor/swagger-ui/. Then update the version and hash in
# service/web/static/vendor/README.md.
set -euo pipefail
VERSION=${1:-5.36.0}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DEST="$ROOT/service/web/static/vendor/swagger-ui"
source "$ROOT/scripts/_npm_pack.sh"
npm_unpack swagger-ui-dist "$VERSION" "$DEST"
for f in swagger-ui-bundle.js swagger-ui.css favicon-32x32.png LICENSE; do
  cp "package/$f" "$DEST/"
done
# the bundle must not fetch anything itself (its default spec URL points at petstore.swagger.io;
# docs.js always passes /openapi.json)
echo "swagger-ui-dist@$VERSION ($(sha256sum "$TGZ" | cut -d' ' -f1) $TGZ) -> $DEST"
ls -l "$DEST"
