"""Layer 7, pictures: riddles and solutions as SVG, PNG, PDF, GIF and MP4.

A :class:`~.drawing.Drawing` (what to draw, format-free) is made by
:mod:`.drawing`, :mod:`.picture` and :mod:`.diagrams`; :func:`.output.write_picture`
writes it by file suffix, :mod:`.animate` writes animations, :mod:`.svg_animation`
animated SVG.  :mod:`.svg_file` and :mod:`.grid_text` write a riddle as a drawing and
as a text grid that :mod:`displace.riddle` reads back.  Renderers are imported
lazily; PNG, GIF and PDF need the ``render`` extra.
"""
