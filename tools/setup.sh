#!/usr/bin/env bash
# Set up hpu on a fresh Debian machine: TeX Live (from Debian packages, when
# missing), a Python venv in .venv, and the hpu package with its test extras.
# Idempotent: re-running it only installs what is missing.
#
#   bash tools/setup.sh            # TeX Live, AUTO-07p, gfortran + venv + hpu[test]
#   HPU_AUTO07P=0 bash tools/setup.sh   # without AUTO-07p and gfortran (the optional cross-check)
set -euo pipefail
cd "$(dirname "$0")/.."

as_root() { if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi; }

apt_packages=()
command -v latexmk >/dev/null || apt_packages+=(latexmk)
command -v pdflatex >/dev/null || apt_packages+=(texlive-latex-base texlive-latex-recommended texlive-pictures texlive-fonts-recommended)
kpsewhich lmodern.sty >/dev/null 2>&1 || apt_packages+=(lmodern)
kpsewhich tikz.sty >/dev/null 2>&1 || apt_packages+=(texlive-pictures)
command -v pdftoppm >/dev/null || apt_packages+=(poppler-utils)
if [ "${HPU_AUTO07P:-1}" = "1" ]; then
  ls /usr/lib/auto-07p/lib/*.o >/dev/null 2>&1 || apt_packages+=(auto-07p)
  command -v gfortran >/dev/null || apt_packages+=(gfortran)
fi
if [ ${#apt_packages[@]} -gt 0 ]; then
  echo "setup: installing Debian packages: ${apt_packages[*]}"
  as_root apt-get update -qq
  DEBIAN_FRONTEND=noninteractive as_root apt-get install -y -qq --no-install-recommends "${apt_packages[@]}" >/dev/null
fi

PYTHON=${PYTHON:-python3}
if [ ! -x .venv/bin/python ]; then
  echo "setup: creating .venv with $($PYTHON --version)"
  "$PYTHON" -m venv .venv
fi
.venv/bin/python -m pip install -q --upgrade pip
.venv/bin/python -m pip install -q -e ".[test]"
echo "setup: done ($(.venv/bin/python -c 'import hpu, numpy, scipy, control, snakemake; print("numpy", numpy.__version__, "scipy", scipy.__version__, "control", control.__version__)'))"
