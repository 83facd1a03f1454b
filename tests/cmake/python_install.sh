#!/usr/bin/env bash
# Python.InstallsIntoSitePackages: `cmake --install BUILD --component python
# --prefix PREFIX` puts _chutedyn and chutedyn.py in PREFIX/SITE, where the
# interpreter imports them (and flies a case) with nothing else on its path.
#   python_install.sh BUILD PREFIX SITE PYTHON CASE
set -euo pipefail
build=$1 prefix=$2 site=$3 python=$4 case=$5
rm -rf "$prefix"
cmake --install "$build" --component python --prefix "$prefix" > /dev/null
dir=$prefix/$site
[ -f "$dir/chutedyn.py" ] || { echo "FAIL: no $dir/chutedyn.py"; exit 1; }
ls "$dir"/_chutedyn*.so > /dev/null || { echo "FAIL: no $dir/_chutedyn*.so"; exit 1; }
cd "$prefix"  # not the build's python/ folder
PYTHONPATH=$dir PYTHONDONTWRITEBYTECODE=1 "$python" -c "
import sys, chutedyn, _chutedyn
assert chutedyn.__file__.startswith('$dir'), chutedyn.__file__
assert _chutedyn.__file__.startswith('$dir'), _chutedyn.__file__
r = chutedyn.run('$case')
assert len(r) == 401 and abs(r['t'][-1] - 40.0) < 1e-9
print('imported from', chutedyn.__file__)
"
echo PASS
