"""Validation report: every comparison wheelrail can make against sources outside it, and,
kept apart, the internal consistency checks.

Each case is of one of two kinds (``Case.kind``): ``outside`` compares our numbers with a
source outside the project (a standard, a published table, CONTACT's reference output, a
closed form, the paper's text), and only these are validation; ``consistency`` compares two
parts of our own code (the rigid solver, the table and the on-line search share one surface
search; the hybrid and online modes share the on-line search), which catches regressions but
proves nothing about the shared parts. No reference value or tolerance is computed by the code
under test. Rows whose agreement was tuned (a scenario parameter chosen to match) or is built
into the model are shown as ``tuned`` / ``built in`` and never counted as passes.

``python -m wheelrail.validate`` runs each case of the case list (``cases.py``), compares our numbers with the
reference each case cites (within the tolerance it states) and writes ``validation.md`` with
tables and PNG figures (``figures/``) into the output folder (default: ``docs/`` of the
repository checkout, else ``./docs``). It exits with 1 when any case that ran is outside its
tolerance (marked FAIL in the report) or raised an error, else 0; cases whose reference data
is missing are reported as SKIPPED, with the reason, and do not change the exit status.

Options::

    --quick          the fast subset for CI: the exact and code references (Hertz, Kalker,
                     FASTSIM), the profile definitions and files, Nadal's formula and the
                     rigid/table/on-line consistency; the full run adds the benchmark geometry
                     from the files and against CONTACT's A-2.2 example, and the flange-climb
                     simulations (Nadal, the paper's figures)
    --out DIR        write validation.md and figures/ into DIR
    --data DIR       the shared reference data folder (test_vectors.md, profiles/, ...)
    --only ID ...    run only these cases (see --list)
    --list           list the cases and exit
    --json PATH      also write the results as JSON (SI values)
    --no-figures     do not draw the PNG figures
    --allow-dirty    write the repository's docs/ from an uncommitted tree (marked)

The report's header shows ``git describe --always --dirty``. The final report must come from a
committed tree: writing the repository's ``docs/validation.md`` from a ``-dirty`` tree is
refused (exit status 2) unless ``--allow-dirty`` is given, and any report from a dirty tree (or
one whose git state is unknown) carries a warning at its top.

The shared data folder is looked up in this order: ``--data``, the environment variable
``WHEELRAIL_SHARED_DATA``, then ``../shared/data`` next to the repository
(``python/wheelrail/../../../shared/data``).

Every reference value is quoted in this package next to its source (``references.py``, or the
case that uses it); when the data folder is present, the values quoted from ``test_vectors.md`` and ``profiles.md`` are checked to appear
there (so a changed reference cannot go unnoticed). Values are SI internally; the report shows
them in the units the sources use (mm, MPa, deg, ...).

The package, one module per part (none imports a later one; ``framework`` and ``references``
import no other)::

    framework.py     rows, cases and their judgement; the run context; figure helpers
    references.py    the reference values quoted from their sources (module-level, so a test
                     can perturb one and watch its case fail)
    mechanics.py     contact mechanics: Hertz, Kalker, FASTSIM
    profiles.py      profiles: S1002, UIC60, the Manchester benchmark's files
    geometry.py      the Manchester benchmark geometry
    simulation.py    flange climb: Nadal and the paper's example
    cases.py         the case list (CASES)
    report.py        running and reporting: the default folders, validation.md, main
    __main__.py      ``python -m wheelrail.validate``

The package re-exports the names that tests and users use (the cases, the references, the row
helpers, ``main``, ...). ``main`` looks up ``CASES``, ``default_data_dir``, ``default_out_dir``
and ``_git_describe`` on the package, so replacing one of them here takes effect.
"""

from __future__ import annotations

import wheelrail as wr  # noqa: F401

from .cases import CASES, TV  # noqa: F401
from .framework import (  # noqa: F401
    NOT_JUDGED, UNITS, Case, CaseResult, Context, Row, _have_matplotlib, built_in, close, flag,
    info, tuned, within,
)
from .geometry import case_manchester_a22, case_manchester_consistency, case_manchester_files  # noqa: F401
from .mechanics import (  # noqa: F401
    CONTACT_GRID_CASES, FASTSIM_CSV, _kalker_linear_refs, case_fastsim_contact,
    case_fastsim_contact_grid, case_fastsim_convergence, case_fastsim_limits, case_hertz,
    case_kalker_contact, case_kalker_linear, case_kalker_table,
)
from .profiles import case_profile_manchester, case_profile_s1002, case_profile_uic60  # noqa: F401
from .references import (  # noqa: F401
    MANCHESTER, MATERIAL, PRR, PRW, REF_A22_ROLL, REF_FASTSIM, REF_GAUGE_POINT_FILE, REF_HERTZ,
    REF_KALKER_CONTACT, REF_NADAL, REF_PAPER, REF_S1002, REF_UIC60, nadal,
)
from .report import (  # noqa: F401
    PARTS, _git_describe, default_data_dir, default_out_dir, main, run_case, write_report,
)
from .simulation import (  # noqa: F401
    NADAL_MU, NADAL_NEAR, case_flange_climb, case_flange_climb_modes, case_nadal_formula,
    case_nadal_simulation,
)

__all__ = ["main", "CASES", "Row", "Case", "CaseResult", "nadal"]
