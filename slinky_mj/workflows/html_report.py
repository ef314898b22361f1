"""A report as one HTML page: its Markdown rendered, figures embedded, the video linked, a 3D replay.

The page is made from the report's Markdown itself, so its text, tables, verdict and figures are the
ones in report.md (or reproduce.md) and no second copy of the text logic exists. Markdown to HTML is
markdown-it-py with tables on: it follows CommonMark, the rules by which report.md is read on a forge
or in an editor, so the page shows what the .md shows. Figures named in the Markdown whose bytes are
given are embedded as base64 PNG, so the page reads offline and alone; the video is linked by relative
path (a side view of a few seconds is megabytes, more than the rest of the page).
"""

from __future__ import annotations

import base64
import html
import os
import pathlib
import urllib.parse
from typing import Optional

from markdown_it import MarkdownIt

STYLE = """
body { font-family: system-ui, sans-serif; max-width: 72em; margin: 2em auto; padding: 0 1em; line-height: 1.45;
       color: #222; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.5em; text-align: left; }
th { background: #f0f0f0; }
img, video { max-width: 100%; height: auto; }
code { background: #f4f4f4; padding: 0 0.2em; }
.replay canvas { width: 100%; max-width: 960px; aspect-ratio: 16 / 9; border: 1px solid #ccc; touch-action: none; }
.replay-controls { display: flex; gap: 1em; align-items: center; max-width: 960px; }
.replay-controls input { flex: 1; }
figcaption { font-style: italic; }
"""


def relative_link(target: os.PathLike, *, page_dir: os.PathLike) -> str:
    """`target` as a URL relative to the folder of the page (forward slashes, odd characters %-escaped)."""
    return urllib.parse.quote(
        pathlib.PurePath(os.path.relpath(os.path.abspath(target), os.path.abspath(page_dir))).as_posix())


def render_html(markdown_text: str, *, figures: dict, video_src: Optional[str] = None,
                video_caption: str = "", replay_html: Optional[str] = None, lead_sections: int = 0) -> str:
    """The page.

    Args:
        markdown_text: the report's Markdown; its first `# ` line is the page title.
        figures: {file name as the Markdown links it: PNG bytes}; those images are embedded.
        video_src: the video's URL relative to the page, or None for no video section.
        video_caption: what the video shows.
        replay_html: `slinky_mj.viz.replay.html(...)`, or None for no replay section.
        lead_sections: `##` sections of the Markdown that come before the video and the replay (the
            comparison's opening table); 0 puts them before the first.
    """
    md = MarkdownIt("commonmark").enable("table")
    tokens = md.parse(markdown_text)
    for token in tokens:
        for child in token.children or ():
            src = child.attrGet("src") if child.type == "image" else None
            if src in figures:
                child.attrSet("src", "data:image/png;base64," + base64.b64encode(figures[src]).decode("ascii"))
    body = md.renderer.render(tokens, md.options, {})
    title = next((line[2:].strip() for line in markdown_text.splitlines() if line.startswith("# ")), "Report")
    extra = []
    if replay_html is not None:
        extra += ["<h2>Replay in 3D</h2>", replay_html]
    if video_src is not None:
        extra += ["<h2>Side view</h2>", "<figure>",
                  f'<video id="side-video" controls preload="metadata" src="{html.escape(video_src)}"></video>',
                  f"<figcaption>{html.escape(video_caption)} (<code>{html.escape(video_src)}</code>)</figcaption>",
                  "</figure>"]
    cut = -1
    for _ in range(lead_sections + 1):
        cut = body.find("<h2>", cut + 1)
        if cut < 0:
            break
    cut = len(body) if cut < 0 else cut
    return "\n".join([
        "<!DOCTYPE html>", '<html lang="en">', "<head>", '<meta charset="utf-8">',
        '<meta name="viewport" content="width=device-width, initial-scale=1">',
        f"<title>{html.escape(title)}</title>", f"<style>{STYLE}</style>", "</head>", "<body>",
        body[:cut], *extra, body[cut:], "</body>", "</html>", ""])
