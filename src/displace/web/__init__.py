"""Layer 9, the web page and its API: ``displace serve`` (the ``web`` extra: FastAPI and uvicorn).

``app`` builds the FastAPI application, ``jobs`` runs solves in worker processes
behind a bounded queue, ``worker`` is what those processes do, ``limits`` protects
the server, ``schemas`` holds the request bodies, ``library`` is the one module
that calls the rest of displace, ``serve`` runs it all with uvicorn, and
``static/`` is the page itself (plain ES modules, no build step).
"""
