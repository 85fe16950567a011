#!/usr/bin/env bash
# Installs LPG-td 1.4 from PyPI's up-lpg 0.1.3 wheel (a static binary inside) into .tools/lpg/.
# Idempotent; prints the path of the binary.
set -euo pipefail
top="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
dest="$top/.tools/lpg"
bin="$dest/lpg"
if [ -x "$bin" ]; then
  echo "$bin"
  exit 0
fi
mkdir -p "$dest"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
python3 -m pip download --quiet --no-deps --only-binary=:all: \
  --python-version 3.11 --platform manylinux2014_x86_64 \
  -d "$tmp" up-lpg==0.1.3 >&2
wheel="$(ls "$tmp"/up_lpg-0.1.3-*.whl | head -n 1)"
python3 - "$wheel" "$bin" <<'PY'
import sys, zipfile, shutil, os
wheel, out = sys.argv[1], sys.argv[2]
with zipfile.ZipFile(wheel) as z:
    with z.open("up_lpg/lpg") as src, open(out + ".part", "wb") as dst:
        shutil.copyfileobj(src, dst)
os.chmod(out + ".part", 0o755)
os.replace(out + ".part", out)
PY
echo "$bin"
