"""Layer 8.5, batch: thousands of riddles on every core here, or on a Dask cluster.

Above the front door (every answer comes from :func:`displace.solve`, so it is
verified), below the command line (``displace batch``, ``solve --portfolio``).

* :mod:`~displace.batch.tasks` — inputs (riddle files, folders, bundled names,
  Rush Hour position lists) as :class:`Task` values, bad ones as :class:`InputProblem`;
* :mod:`~displace.batch.work` — what a worker runs: :func:`solve_chunk`, one result line per riddle;
* :mod:`~displace.batch.backends` — :class:`InProcess`, :class:`ProcessPool`,
  :class:`DaskCluster` (chunks, a dead worker's chunk retried);
* :mod:`~displace.batch.results` — the results file (JSON lines), read back to resume;
* :mod:`~displace.batch.run` — :func:`run_batch`, the driver;
* :mod:`~displace.batch.summary` — counts, time percentiles, rate, exit code;
* :mod:`~displace.batch.portfolio` — several planners racing on one riddle.

Examples
--------
>>> import pathlib, tempfile
>>> from displace.batch import InProcess, Options, read_inputs, run_batch
>>> tasks, problems = read_inputs(["thesis/obstacles-2", "thesis/translation"])
>>> out = pathlib.Path(tempfile.mkdtemp()) / "results.jsonl"
>>> run = run_batch(tasks, Options(), out, InProcess())
>>> run.summary.solved, run.summary.exit_code
(2, 0)
"""

from .backends import DaskCluster, InProcess, ProcessPool, default_jobs
from .portfolio import PORTFOLIO, solve_portfolio
from .results import ResultsFile, read_results
from .run import BatchRun, run_batch
from .summary import Summary
from .tasks import InputProblem, Task, read_inputs
from .work import Options, solve_chunk, solve_task

__all__ = [
    "PORTFOLIO",
    "BatchRun",
    "DaskCluster",
    "InProcess",
    "InputProblem",
    "Options",
    "ProcessPool",
    "ResultsFile",
    "Summary",
    "Task",
    "default_jobs",
    "read_inputs",
    "read_results",
    "run_batch",
    "solve_chunk",
    "solve_portfolio",
    "solve_task",
]
