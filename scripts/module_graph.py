#!/usr/bin/python3
"""Draws the module dependency graph of docs/architecture.md from the CMake files, as Mermaid.

Reads every shm_add_module(NAME ... PUBLIC_DEPS ... PRIVATE_DEPS ...) under src/ and the shm::
libraries the apps and the Python module link, drops each edge another path already implies
(a transitive reduction) and writes the graph between the `<!-- modules:begin -->` and
`<!-- modules:end -->` lines of docs/architecture.md.

  scripts/module_graph.py [ROOT]      (default: the repository this script is in)
"""
import glob
import os
import re
import sys

from marked_block import replace_block

BEGIN, END = "<!-- modules:begin -->", "<!-- modules:end -->"


def modules(root):
    """{module: {the shm:: modules it links}} for src/*/ and the apps and python targets."""
    deps = {}
    for path in sorted(glob.glob(os.path.join(root, "src", "*", "CMakeLists.txt"))):
        with open(path) as f:
            text = f.read()
        for name, body in re.findall(r"shm_add_module\((\w+)(.*?)\)", text, re.S):
            deps[name] = set(re.findall(r"shm::(\w+)", body))
    for user in ["apps", "python"]:
        with open(os.path.join(root, user, "CMakeLists.txt")) as f:
            links = re.findall(r"target_link_libraries\(([^)]*)\)", f.read())
        deps[user] = {m for body in links for m in re.findall(r"shm::(\w+)", body) if m in deps}
    return deps


def reduce(deps):
    """Each module's dependencies that no other of its dependencies already reaches."""
    def reach(m, seen):
        for d in deps[m]:
            if d not in seen:
                seen.add(d)
                reach(d, seen)
        return seen
    return {m: {d for d in ds if not any(d in reach(o, set()) for o in ds - {d})} for m, ds in deps.items()}


def mermaid(deps):
    """The graph, the modules with the longest chains below them first."""
    depth = {}
    def below(m):
        if m not in depth:
            depth[m] = 1 + max((below(d) for d in deps[m]), default=0)
        return depth[m]
    order = sorted(deps, key=lambda m: (-below(m), m))
    lines = ["```mermaid", "flowchart TD", "  traffic_sumo[traffic/sumo]"]
    lines += [f"  {m} --> {d}" for m in order for d in sorted(deps[m], key=order.index)]
    return "\n".join(lines + ["```"])


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    replace_block(os.path.join(root, "docs", "architecture.md"), BEGIN, END, mermaid(reduce(modules(root))),
                  "module_graph.py")


if __name__ == "__main__":
    main()
