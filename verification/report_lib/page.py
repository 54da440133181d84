"""The generated parts of docs/verification.md: the text between `<!-- generated: NAME -->` and
`<!-- end: NAME -->` is GENERATORS[NAME] of the JSON; everything else on the page is left alone."""
import re

from .tables import GENERATORS

MARK = re.compile(r"(<!-- generated: ([\w-]+) -->\n)(.*?)(<!-- end: \2 -->)", re.S)


def render(page, report):
    """The page with every marked block written from `report`; raises on a marker without a table."""
    seen = set()

    def fill(m):
        name = m.group(2)
        if name not in GENERATORS:
            raise KeyError(f"docs/verification.md: marker '{name}' has no table (known: {', '.join(GENERATORS)})")
        seen.add(name)
        return m.group(1) + GENERATORS[name](report) + "\n" + m.group(4)

    text = MARK.sub(fill, page)
    missing = set(GENERATORS) - seen
    if missing:
        raise KeyError(f"docs/verification.md: no marker for {', '.join(sorted(missing))}")
    return text
