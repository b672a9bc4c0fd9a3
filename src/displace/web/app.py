# Over 400 lines: every route of the API in one file, as FastAPI applications are read.
"""The web application: the API under ``/api/`` and the single-page front end at ``/``.

:func:`create_app` builds a FastAPI application around a :class:`~.jobs.JobRunner`
(started and stopped with the application).  Every answer is JSON in the
project's own formats, every error is ``{"message": ..., "problems": [...]}``
with a status code that says what went wrong (never a stack trace): 404 for an
unknown riddle or job, 413 for an oversized body, 422 for malformed JSON or an
invalid riddle (each problem with its JSON path), 503 with ``Retry-After`` when
the queue is full.  OpenAPI is at ``/docs``.

Examples
--------
>>> from fastapi.testclient import TestClient
>>> with TestClient(create_app(workers=1)) as client:
...     client.get("/api/riddles/thesis/translation").json()["name"]
'translation'
"""

from __future__ import annotations

import json
import logging
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Any

from fastapi import FastAPI, HTTPException, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse, Response, StreamingResponse
from fastapi.staticfiles import StaticFiles

from . import library
from .jobs import Job, JobRunner, QueueFull
from .limits import BodySizeLimit, ServerLimits
from .schemas import (
    HintRequest,
    RenderRequest,
    RiddleRef,
    RiddleSummary,
    SolveRequest,
    TravelRequest,
    Validation,
)
from .worker import HintTask, RenderTask, SolveTask

__all__ = ["ServerSettings", "create_app"]

log = logging.getLogger("displace.web")


@dataclass(frozen=True)
class ServerSettings:
    """How one server runs: its workers, queue, limits and the catalogue file it offers."""

    workers: int = 1
    max_queue: int = 16
    keep_seconds: float = 600.0
    grace: float = 10.0
    limits: ServerLimits = field(default_factory=ServerLimits)
    db: Path | None = None  # a riddle catalogue offered beside the bundled riddles


class ApiError(Exception):
    """An error answer: status, message and, for invalid input, the problems with their paths."""

    def __init__(
        self,
        status: int,
        message: str,
        problems: list[dict[str, str]] | None = None,
        headers: dict[str, str] | None = None,
    ) -> None:
        super().__init__(message)
        self.status, self.message = status, message
        self.problems, self.headers = problems, headers


def _static_dir() -> Path:
    return Path(str(resources.files(__package__).joinpath("static")))


def create_app(settings: ServerSettings | None = None, **overrides: Any) -> FastAPI:
    """The FastAPI application; ``overrides`` replace fields of ``settings``."""
    from dataclasses import replace

    settings = replace(settings or ServerSettings(), **overrides)
    limits = settings.limits
    if settings.db is not None:
        library.check_catalogue(settings.db)  # a foreign or corrupt file is refused before serving
    runner = JobRunner(
        settings.workers, max_queue=settings.max_queue,
        keep_seconds=settings.keep_seconds, grace=settings.grace,
    )  # fmt: skip

    @asynccontextmanager
    async def lifespan(app: FastAPI) -> AsyncIterator[None]:
        await runner.start()
        try:
            yield
        finally:
            await runner.stop()

    app = FastAPI(
        title="displace",
        summary="Solve, verify, draw and play 2D object displacement riddles.",
        version=library.version(),
        lifespan=lifespan,
    )
    app.state.runner = runner
    app.state.settings = settings
    app.add_middleware(BodySizeLimit, max_bytes=limits.body_bytes)
    _error_handlers(app)

    # ------------------------------------------------------------ riddles
    @app.get("/api/riddles", response_model=list[RiddleSummary], tags=["riddles"])
    def list_riddles() -> list[dict[str, Any]]:
        """The riddles this server offers: the bundled library, then its catalogue's (``catalogue/NAME``)."""
        offered = library.bundled_riddles()
        if settings.db is not None:
            offered += library.catalogue_riddles(settings.db)
        return offered

    @app.get("/api/riddles/{name:path}", tags=["riddles"])
    def get_riddle(name: str) -> dict[str, Any]:
        """One riddle's ``displace-riddle/1`` document; names hold slashes (``thesis/obstacles-8``)."""
        doc = _document(name)
        if doc is None:
            raise ApiError(404, f"no riddle named {name!r} (GET /api/riddles lists them)")
        return doc

    def _document(name: str) -> dict[str, Any] | None:
        doc = library.bundled_document(name)
        if doc is None and settings.db is not None:
            doc = library.catalogue_document(settings.db, name)
        return doc

    @app.get("/api/options", tags=["riddles"])
    def get_options() -> dict[str, Any]:
        """The planners, searches and heuristics a solve may name, and the server's limits."""
        return library.options() | {
            "limits": {
                **library.FORMAT_LIMITS,
                "body_bytes": limits.body_bytes,
                "default_time_limit": limits.default_seconds,
                "max_time_limit": limits.max_seconds,
                "workers": settings.workers,
                "max_queue": settings.max_queue,
            }
        }

    @app.post("/api/validate", response_model=Validation, tags=["riddles"])
    def validate(riddle: dict[str, Any]) -> dict[str, Any]:
        """Check a riddle document; every problem with its severity and JSON path."""
        parsed, problems = library.check_riddle(riddle)
        return {
            "valid": parsed is not None,
            "problems": [library.problem_json(p) for p in problems],
        }

    # ------------------------------------------------------------ solving
    @app.post("/api/solve", status_code=202, tags=["solve"])
    async def solve(body: SolveRequest) -> JSONResponse:
        """Start a solve: ``202 {"job": ID}``; follow it at ``/api/jobs/{ID}`` or its ``/events``."""
        _check_names(body.planner, body.search, body.heuristic)
        riddle = await run_in_threadpool(_resolve, body)
        seconds = limits.time_limit(body.time_limit)
        task = SolveTask(
            riddle=library.riddle_json(riddle), planner=body.planner.lower(),
            search=body.search.lower() if body.search else None, heuristic=body.heuristic,
            seconds=seconds, memory_mb=limits.memory_mb,
        )  # fmt: skip
        job = _submit("solve", task, seconds)
        return JSONResponse(
            {"job": job.id, "time_limit": seconds},
            status_code=202,
            headers={"Location": f"/api/jobs/{job.id}"},
        )

    @app.get("/api/jobs/{job_id}", tags=["solve"])
    async def job_status(job_id: str) -> dict[str, Any]:
        """``{"state": queued|running|done|cancelled|failed, "progress", "solution", "message"}``."""
        return _public(_job(job_id))

    @app.delete("/api/jobs/{job_id}", tags=["solve"])
    async def cancel_job(job_id: str) -> dict[str, Any]:
        """Cancel a job: a queued one ends at once; a running search is stopped on the server."""
        job = _job(job_id)
        runner.cancel(job)
        return _public(job)

    @app.get("/api/jobs/{job_id}/events", tags=["solve"])
    async def job_events(job_id: str) -> StreamingResponse:
        """Server-sent events: ``progress`` while the job runs, then one ``end`` with its final status."""
        job = _job(job_id)

        async def stream() -> AsyncIterator[str]:
            yield "retry: 2000\n\n"
            async for seen in runner.watch(job):
                if seen is None:
                    yield ": still running\n\n"
                    continue
                event = "end" if seen.terminal else "progress"
                yield f"event: {event}\ndata: {json.dumps(_public(seen))}\n\n"

        return StreamingResponse(
            stream(), media_type="text/event-stream", headers={"Cache-Control": "no-store"}
        )

    @app.post("/api/hint", tags=["play"])
    async def hint(body: HintRequest) -> dict[str, Any]:
        """The next move from a state and how many moves remain (a real, budgeted solve)."""
        _check_names(body.planner, None, None)
        riddle = await run_in_threadpool(_resolve, body)
        state = await run_in_threadpool(_state, riddle, body.state)
        seconds = limits.hint_time_limit(body.time_limit)
        task = HintTask(
            riddle=library.riddle_json(riddle), state=[list(p) for p in state],
            planner=body.planner.lower(), seconds=seconds, memory_mb=limits.memory_mb,
        )  # fmt: skip
        job = await _run("hint", task, seconds)
        return job.result | {"time_limit": seconds}

    # ------------------------------------------------------------ play and pictures
    @app.post("/api/travel", tags=["play"])
    def travel(body: TravelRequest) -> dict[str, Any]:
        """How far ``piece`` may slide along ``direction`` (or turn ``ccw``/``cw``) from ``state``.

        ``distance`` is in the riddle's units for a slide and degrees for a turn;
        ``null`` means unbounded (a full turn is free).
        """
        riddle = _resolve(body)
        state = _state(riddle, body.state)
        if body.piece not in {p.id for p in riddle.pieces}:
            raise ApiError(
                422,
                f"no piece {body.piece!r}",
                [_problem("piece", f"riddle has no piece {body.piece!r}")],
            )
        direction = body.direction
        if not isinstance(direction, str) and (len(direction) != 2 or direction == [0.0, 0.0]):
            raise ApiError(
                422,
                "a direction is [dx, dy], not zero",
                [_problem("direction", "must be [dx, dy], not zero")],
            )
        why = library.moves_allowed(riddle.piece(body.piece), direction)
        if why is not None:
            raise ApiError(422, why, [_problem("direction", why)])
        if isinstance(direction, str):
            ccw, cw = library.piece_turn(riddle, state, body.piece)
            distance, unit = (ccw if direction == "ccw" else cw), "degrees"
        else:
            distance, unit = library.piece_travel(riddle, state, body.piece, direction), "length"
        return {"piece": body.piece, "direction": direction, "unit": unit,
                "distance": distance if distance != float("inf") else None}  # fmt: skip

    @app.post(
        "/api/render",
        tags=["play"],
        responses={200: {"content": {"image/gif": {}, "image/svg+xml": {}}}},
        response_class=Response,
    )
    async def render(body: RenderRequest) -> Response:
        """A solution as an animated GIF (drawn by a worker) or an SVG picture."""
        riddle = await run_in_threadpool(_resolve, body)
        try:
            solution = library.solution_of(body.solution)
        except ValueError as exc:
            problems = [
                {**library.problem_json(p), "path": "solution." + p.path if p.path else "solution"}
                for p in getattr(exc, "problems", [])
            ]
            raise ApiError(422, "invalid solution", problems) from None
        bad = library.move_problems(riddle, solution)
        if bad:
            raise ApiError(
                422, "the solution does not fit the riddle", [library.problem_json(p) for p in bad]
            )
        if body.step is not None and body.step > len(solution.moves):
            raise ApiError(422, f"step {body.step}: the solution has {len(solution.moves)} moves",
                           [_problem("step", f"at most {len(solution.moves)}")])  # fmt: skip
        if body.format == "svg":
            svg = await run_in_threadpool(
                library.render_svg, riddle, solution, step=body.step, width=body.width
            )
            return Response(svg, media_type="image/svg+xml")
        if not solution.moves:
            raise ApiError(
                422, "the solution has no moves to animate", [_problem("solution.moves", "empty")]
            )
        frames = len(solution.moves) * max(1, round(body.fps * body.seconds_per_move)) + 1
        if frames > limits.max_frames:
            raise ApiError(
                422,
                f"the animation would have {frames} frames; the limit is {limits.max_frames} "
                "(lower fps or seconds_per_move)",
                [_problem("fps", "too many frames")],
            )
        task = RenderTask(
            riddle=library.riddle_json(riddle), solution=body.solution, width=body.width,
            fps=body.fps, seconds_per_move=body.seconds_per_move,
        )  # fmt: skip
        job = await _run("render", task, limits.render_seconds)
        name = (riddle.name or "solution").replace('"', "")
        return Response(
            job.result,
            media_type="image/gif",
            headers={"Content-Disposition": f'inline; filename="{name}.gif"'},
        )

    # ------------------------------------------------------------ the page
    static = _static_dir()

    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(static / "index.html", headers={"Cache-Control": "no-cache"})

    app.mount("/static", StaticFiles(directory=static), name="static")

    # ------------------------------------------------------------ helpers
    def _resolve(body: RiddleRef) -> Any:
        if (body.riddle is None) == (body.name is None):
            raise ApiError(422, 'give either "riddle" (a document) or "name" (an offered riddle)',
                           [_problem("riddle", "give exactly one of riddle and name")])  # fmt: skip
        if body.name is not None:
            offered = library.bundled_riddle(body.name)
            if offered is None and settings.db is not None:
                doc = library.catalogue_document(settings.db, body.name)
                offered = None if doc is None else library.check_riddle(doc)[0]
            if offered is None:
                raise ApiError(404, f"no riddle named {body.name!r} (GET /api/riddles lists them)")
            return offered
        riddle, problems = library.check_riddle(body.riddle)
        if riddle is None:
            errors = [library.problem_json(p) for p in problems if p.severity == "error"]
            for e in errors:
                e["path"] = "riddle." + e["path"] if e["path"] else "riddle"
            raise ApiError(422, f"invalid riddle: {len(errors)} problem(s)", errors)
        return riddle

    def _state(riddle: Any, raw: list[list[float]] | None) -> Any:
        if raw is None:
            return riddle.start_state()
        state, problems = library.check_state(riddle, raw)
        if problems:
            raise ApiError(422, "invalid state: " + problems[0].message,
                           [library.problem_json(p) for p in problems])  # fmt: skip
        return state

    def _check_names(planner: str, search: str | None, heuristic: str | None) -> None:
        opts = library.options()
        for value, allowed, what in (
            (planner, [p["name"] for p in opts["planners"]], "planner"),
            (search, opts["searches"], "search"),
            (heuristic, opts["heuristics"], "heuristic"),
        ):
            if value is not None and value.lower() not in allowed:
                msg = f"unknown {what} {value!r}; choose from {', '.join(allowed)}"
                raise ApiError(422, msg, [_problem(what, msg)])

    def _submit(kind: str, task: Any, seconds: float) -> Job:
        try:
            return runner.submit(kind, task, seconds=seconds)
        except QueueFull as exc:
            raise ApiError(503, str(exc), headers={"Retry-After": str(exc.retry_after)}) from None

    async def _run(kind: str, task: Any, seconds: float) -> Job:
        job = _submit(kind, task, seconds)
        try:
            await runner.wait(job)
        finally:
            if not job.terminal:  # the client went away: stop the work it asked for
                runner.cancel(job)
            runner.forget(job)
        if job.state != "done":
            raise ApiError(
                500 if job.state == "failed" else 503, f"the {kind} {job.state}: {job.message}"
            )
        return job

    def _job(job_id: str) -> Job:
        job = runner.get(job_id)
        if job is None:
            raise ApiError(
                404,
                f"no job {job_id!r} (unknown, or forgotten {settings.keep_seconds:g} s after it ended)",
            )
        return job

    return app


def _public(job: Job) -> dict[str, Any]:
    out: dict[str, Any] = {"job": job.id, "kind": job.kind, "state": job.state,
                           "progress": job.progress, "time_limit": job.seconds}  # fmt: skip
    if job.cancel_requested is not None and not job.terminal:
        out["cancelling"] = True
    if job.result is not None and job.kind == "solve":
        out["solution"] = job.result
    if job.message:
        out["message"] = job.message
    return out


def _not_an_object(body: bytes) -> dict[str, Any]:
    """The error for a body that was not read as a JSON object (bad JSON, or not an object)."""
    try:
        value = json.loads(body)
    except (ValueError, UnicodeDecodeError) as exc:
        return {"message": f"malformed JSON: {exc}", "problems": [_problem("", "not JSON")]}
    kind = type(value).__name__ if not isinstance(value, dict) else "an object not sent as JSON"
    return {"message": f"the body must be a JSON object (Content-Type: application/json), got {kind}",
            "problems": [_problem("", "must be a JSON object")]}  # fmt: skip


def _problem(path: str, message: str) -> dict[str, str]:
    return {"severity": "error", "path": path, "message": message}


def _error_handlers(app: FastAPI) -> None:
    @app.exception_handler(ApiError)
    async def api_error(request: Request, exc: ApiError) -> JSONResponse:
        body: dict[str, Any] = {"message": exc.message}
        if exc.problems is not None:
            body["problems"] = exc.problems
        return JSONResponse(body, status_code=exc.status, headers=exc.headers)

    @app.exception_handler(HTTPException)
    async def http_error(request: Request, exc: HTTPException) -> JSONResponse:
        if exc.status_code == 400 and "parsing the body" in str(exc.detail):  # not UTF-8, say
            return JSONResponse({"message": "malformed JSON: the body could not be read as JSON text",
                                 "problems": [_problem("", "not JSON")]}, status_code=422)  # fmt: skip
        return JSONResponse({"message": str(exc.detail)}, status_code=exc.status_code,
                            headers=getattr(exc, "headers", None))  # fmt: skip

    from starlette.exceptions import HTTPException as StarletteHTTPException

    app.add_exception_handler(StarletteHTTPException, http_error)  # type: ignore[arg-type]

    @app.exception_handler(RequestValidationError)
    async def invalid_request(request: Request, exc: RequestValidationError) -> JSONResponse:
        problems = []
        for err in exc.errors():
            loc = [p for p in err.get("loc", ()) if p != "body"]
            if err.get("type") == "json_invalid":
                ctx = err.get("ctx") or {}
                return JSONResponse(
                    {
                        "message": f"malformed JSON: {ctx.get('error', err.get('msg'))}",
                        "problems": [_problem("", "not JSON")],
                    },
                    status_code=422,
                )
            if not loc and err.get("type") == "missing":
                return JSONResponse({"message": "the request has no body: send a JSON object",
                                     "problems": [_problem("", "missing")]}, status_code=422)  # fmt: skip
            if not loc and err.get("type") in ("dict_type", "model_attributes_type"):
                return JSONResponse(_not_an_object(await request.body()), status_code=422)
            problems.append(_problem(library.json_path(loc), err.get("msg", "invalid")))
        return JSONResponse({"message": "invalid request", "problems": problems}, status_code=422)

    @app.exception_handler(Exception)
    async def internal(request: Request, exc: Exception) -> JSONResponse:
        log.exception("internal error on %s %s", request.method, request.url.path)
        return JSONResponse({"message": f"internal error ({type(exc).__name__})"}, status_code=500)
