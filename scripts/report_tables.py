"""Tables of an mrpb report and the page they make, written as markdown, LaTeX and HTML.

A cell is text; "**x**" marks a bold cell in every format (the best value of a row). A Link cell
is a relative link (in HTML an <a>, elsewhere its target); a Code cell a command (<code> in HTML).
Every file is written atomically: a temporary file beside it, then renamed over it.
"""
import hashlib
import html
import math
import os
import re
import sys

PLAIN_NAME = re.compile(r"[A-Za-z0-9_@][A-Za-z0-9_.@-]{0,99}")


def pyplot(skipping):
    """matplotlib.pyplot on the Agg backend, or None (saying "skipping <skipping>") without it."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        return plt
    except ImportError:
        print(f"report: matplotlib not found, skipping {skipping}", file=sys.stderr)
        return None


def safe_name(text):
    """`text` as one file name: itself when it is plain (letters, digits, _ . @ -, not starting
    with . or -), else its plain characters plus a hash of the whole, so that names from a results
    database ("../../x", "/etc/x") never leave the report folder and never collide."""
    text = str(text)
    if PLAIN_NAME.fullmatch(text):
        return text
    plain = re.sub(r"[^A-Za-z0-9_.@-]", "_", text).lstrip(".-")[:48]
    return f"{plain}-{hashlib.sha1(text.encode('utf-8', 'surrogatepass')).hexdigest()[:10]}"


class Link(str):
    """A cell linking to `href` (relative to the report folder) shown as `text` in HTML; as text
    (markdown, LaTeX) it is the target itself."""

    def __new__(cls, href, text):
        cell = super().__new__(cls, href)
        cell.href, cell.text = href, text
        return cell


class Code(str):
    """A cell holding a command to run."""


def write_atomically(path, text):
    """Writes `text` to `path` through a temporary file in the same folder and a rename, so that
    a reader never sees half a file and a failed write leaves the old one."""
    tmp = f"{path}.tmp{os.getpid()}"
    try:
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, path)
    except BaseException:
        if os.path.exists(tmp):
            os.remove(tmp)
        raise


class Table:
    """A titled grid of text cells. `name` is its file name in tables/ (without extension);
    `legend` is a list of sentences saying what the numbers are."""

    def __init__(self, name, caption, header, body, legend=()):
        self.name, self.caption, self.header, self.body, self.legend = name, caption, header, body, list(legend)


class Details:
    """Tables a reader opens on demand (HTML <details>); other formats show them in place."""

    def __init__(self, summary, tables):
        self.summary, self.tables = summary, tables


class Figure:
    def __init__(self, caption, images):
        self.caption, self.images = caption, images


class Part:
    """A numbered part of the report: a heading, a sentence on what it is, its items."""

    def __init__(self, title, intro, items):
        self.title, self.intro, self.items = title, intro, items


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    return f"{v:.{digits}f}"


def bold(text):
    return f"**{text}**"


def split_bold(text):
    return (text[2:-2], True) if len(text) > 4 and text.startswith("**") and text.endswith("**") else (text, False)


def markdown(header, body):
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(r) + " |" for r in body]
    return "\n".join(out) + "\n"


def markdown_table(t):
    legend = "".join(f"{line}\n" for line in t.legend)
    return f"### {t.caption}\n\n" + (legend + "\n" if legend else "") + markdown(t.header, t.body)


def tex_escape(s):
    s = s.replace("\\", r"\textbackslash{}")
    for c in "_%&#$":
        s = s.replace(c, "\\" + c)
    return s.replace("^2", r"$^2$").replace("^3", r"$^3$")


def latex_table(t):
    def cell(c):
        text, strong = split_bold(c)
        return r"\textbf{" + tex_escape(text) + "}" if strong else tex_escape(text)

    caption = " ".join([t.caption + "."] + t.legend)
    out = [r"\begin{table}[t]", r"\centering", r"\caption{" + tex_escape(caption) + "}",
           r"\begin{tabular}{l" + "r" * (len(t.header) - 1) + "}", r"\hline",
           " & ".join(tex_escape(h) for h in t.header) + r" \\", r"\hline"]
    out += [" & ".join(cell(c) for c in r) + r" \\" for r in t.body]
    out += [r"\hline", r"\end{tabular}", r"\end{table}"]
    return "\n".join(out) + "\n"


def breakable(text):
    """Escaped, with a line-break opportunity after each "@", so a long planner@config label may
    wrap where a table would otherwise be wider than the page."""
    return html.escape(text).replace("@", "@<wbr>")


def html_table(t):
    def cell(c):
        if isinstance(c, Link):
            return f"<td><a href='{html.escape(c.href)}'>{html.escape(c.text)}</a></td>"
        if isinstance(c, Code):
            return f"<td class='code'><code>{html.escape(c).replace('/', '/<wbr>')}</code></td>"
        text, strong = split_bold(c)
        return f"<td><b>{breakable(text)}</b></td>" if strong else f"<td>{breakable(text)}</td>"

    parts = [f"<h3 id='{html.escape(t.name)}'>{html.escape(t.caption)}</h3>"]
    parts += [f"<p class='legend'>{html.escape(line)}</p>" for line in t.legend]
    parts.append("<div class='scroll'><table><tr>" + "".join(f"<th>{breakable(h)}</th>" for h in t.header) + "</tr>")
    parts += ["<tr>" + "".join(cell(c) for c in r) + "</tr>" for r in t.body]
    parts.append("</table></div>")
    return "\n".join(parts)


def tables_of(item):
    return item.tables if isinstance(item, Details) else [item] if isinstance(item, Table) else []


def write_table_files(out, parts):
    """tables/<name>.md and .tex for every table."""
    os.makedirs(os.path.join(out, "tables"), exist_ok=True)
    for p in parts:
        for item in p.items:
            for t in tables_of(item):
                name = safe_name(t.name)
                write_atomically(os.path.join(out, "tables", name + ".md"), markdown_table(t))
                write_atomically(os.path.join(out, "tables", name + ".tex"), latex_table(t))


def write_markdown(out, parts, title):
    """report.md: the whole report, top down, tables and links to the plots."""
    lines = [f"# {title}\n"]
    for n, p in enumerate(parts, 1):
        lines.append(f"## {n}. {p.title}\n\n{p.intro}\n")
        for item in p.items:
            if isinstance(item, Figure):
                lines.append(f"### {item.caption}\n\n" + "".join(f"![{i}](plots/{i})\n" for i in item.images))
            else:
                lines += [markdown_table(t) for t in tables_of(item)]
    write_atomically(os.path.join(out, "report.md"), "\n".join(lines))


STYLE = """body{font-family:sans-serif;margin:2em;max-width:1400px}
table{border-collapse:collapse;font-size:12px;margin-bottom:1em}
td,th{border:1px solid #ccc;padding:2px 6px;text-align:right}
th{vertical-align:bottom}
td:first-child,th:first-child{text-align:left}
.scroll{overflow-x:auto}.legend{font-size:12px;color:#444;margin:0.2em 0;max-width:60em}
td.code{text-align:left;font-size:11px}
img{max-width:48%;margin:4px}nav li{margin:0.2em 0}details{margin-bottom:1em}"""


def html_item(item):
    if isinstance(item, Table):
        return html_table(item)
    if isinstance(item, Details):
        return (f"<details><summary>{html.escape(item.summary)}</summary>\n" +
                "\n".join(html_table(t) for t in item.tables) + "\n</details>")
    return (f"<h3>{html.escape(item.caption)}</h3>" +
            "".join(f"<img src='plots/{html.escape(i)}' alt='{html.escape(i)}'>" for i in item.images))


def write_index(out, parts, title, subtitle):
    """index.html: the report without a server; a contents list, then the parts in order."""
    toc = "".join(f"<li><a href='#part{n}'>{html.escape(p.title)}</a></li>" for n, p in enumerate(parts, 1))
    page = ["<!doctype html><html><head><meta charset='utf-8'>", f"<title>{html.escape(title)}</title>",
            f"<style>{STYLE}</style></head><body>", f"<h1>{html.escape(title)}</h1>",
            f"<p>{html.escape(subtitle)}</p>", f"<nav><ol>{toc}</ol></nav>"]
    for n, p in enumerate(parts, 1):
        page.append(f"<h2 id='part{n}'>{n}. {html.escape(p.title)}</h2><p>{html.escape(p.intro)}</p>")
        page += [html_item(item) for item in p.items]
    page.append("</body></html>")
    write_atomically(os.path.join(out, "index.html"), "\n".join(page))
