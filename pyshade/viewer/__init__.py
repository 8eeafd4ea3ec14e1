"""``pyshade view``: a scene or mesh file in a window, drawn by the headless Renderer.

``controls`` (keys and mouse to scene changes, no window needed), ``window`` (glfw),
``present`` (the image into the window), ``watch`` (``--watch``), ``model`` (what a file
becomes). Only ``window`` imports glfw.
"""
