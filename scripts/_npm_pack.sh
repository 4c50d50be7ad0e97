# Sourced by the vendor_*.sh scripts: `npm_unpack PACKAGE VERSION DEST` downloads the npm tarball
# of PACKAGE@VERSION with `npm pack` (which checks the registry's sha512 integrity), unpacks it in
# a temporary folder (removed on exit) and leaves the shell there, with $TGZ the tarball's name
# and DEST emptied of the files it held before (created if absent).
set -euo pipefail
npm_unpack() {
  local package=$1 version=$2 dest=$3
  TMP=$(mktemp -d)
  trap 'rm -rf "$TMP"' EXIT
  cd "$TMP"
  TGZ=$(npm pack --silent "$package@$version")
  tar -xzf "$TGZ"
  mkdir -p "$dest"
  find "$dest" -maxdepth 1 -type f ! -name README.md -delete
}
