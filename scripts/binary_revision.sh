# Sourced by the A/B scripts: binary_revision BINARY prints the revision a zsweep binary records
# (context.build, 12 digits, "(dirty)" where built from a dirty tree), "unknown" where it
# records none.
binary_revision() {
  "$1" render cube:2 --size 8 2>/dev/null |
    python3 -c 'import json,sys; b=json.load(sys.stdin).get("context",{}).get("build",{}); print(b.get("revision","unknown")[:12] + (" (dirty)" if b.get("dirty") else ""))' 2>/dev/null ||
    echo unknown
}
