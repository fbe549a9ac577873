"""The block of a generated file that a script writes: the lines between a begin and an end marker
(README.md's results tables, docs/architecture.md's module graph); the rest of the file is kept."""


def replace_block(path, begin, end, body, tool):
    """Puts `body` between the one `begin` line and the one `end` line after it in `path`."""
    with open(path) as f:
        text = f.read()
    if text.count(begin) != 1 or text.count(end) != 1 or text.index(begin) > text.index(end):
        raise SystemExit(f"{tool}: {path} needs one '{begin}' line and one '{end}' line after it")
    head, rest = text.split(begin)
    with open(path, "w") as f:
        f.write(head + begin + "\n" + body + "\n" + end + rest.split(end, 1)[1])
