#!/usr/bin/env bash
# Refresh the OPC UA NodeSets the OPC UA server loads (service/opcua.py).
#
#     scripts/vendor_nodesets.sh [VERSION]     # default: the version pinned below
#
# Downloads the npm tarball of node-opcua-nodesets with `npm pack` (it checks the registry's
# sha512 integrity) and copies into service/opcua_nodesets/ the NodeSet2 XML files of
#   OPC 10000-100 Devices (DI), OPC 10000-200 Industrial Automation (IA, required by Machinery),
#   OPC 40001-1 Machinery, OPC 10031-4 ISA-95 Job Control (required by Machinery Jobs) and
#   OPC 40001-3 Machinery Job Management,
# and the package's LICENSE (MIT). Then update the version in service/opcua_nodesets/README.md.
set -euo pipefail
VERSION=${1:-2.182.0}
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
DEST="$ROOT/service/opcua_nodesets"
source "$ROOT/scripts/_npm_pack.sh"
npm_unpack node-opcua-nodesets "$VERSION" "$DEST"
for f in Opc.Ua.Di.NodeSet2.xml Opc.Ua.IA.NodeSet2.xml Opc.Ua.Machinery.NodeSet2.xml \
         opc.ua.isa95-jobcontrol.nodeset2.xml Opc.Ua.Machinery.Jobs.Nodeset2.xml; do
  cp "package/nodesets/$f" "$DEST/"
done
cp package/LICENSE "$DEST/LICENSE"
echo "node-opcua-nodesets@$VERSION ($(sha256sum "$TGZ" | cut -d' ' -f1) $TGZ) -> $DEST"
ls -l "$DEST"
