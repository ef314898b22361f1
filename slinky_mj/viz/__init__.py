"""Pictures: offscreen rendering, the spring mesh, and figures."""
