# Sourced by the trial scripts that both train and plan: sets `py` (PY, a Python with
# training/requirements.lock installed) and `cnrrt_py` (CNRRT_PY, a Python with the cnrrt
# package, README), both .venv/bin/python by default, and stops the calling script before it
# trains or writes anything when either cannot import what it needs.
py=${PY:-.venv/bin/python}
cnrrt_py=${CNRRT_PY:-.venv/bin/python}
caller=$(basename "$0")
$py -c "import torch" || { echo "$caller: PY=$py cannot import torch" >&2; exit 1; }
$cnrrt_py -c "import cnrrt" || { echo "$caller: CNRRT_PY=$cnrrt_py cannot import cnrrt" >&2; exit 1; }
