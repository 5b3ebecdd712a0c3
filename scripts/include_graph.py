#!/usr/bin/env python3
"""The folder-level include graph of the sources, as Graphviz DOT.

    scripts/include_graph.py > graph.dot                 # DOT on stdout
    scripts/include_graph.py --svg docs/include_graph.svg  # rendered with Graphviz's dot

Each node is a folder (core/geometry, ui/stepper, app/cli, ...); an arrow A -> B means files in A
include files of B, labelled with the number of such includes. The core's folders are ranked by
their layer (core/CMakeLists.txt), the lowest on top, so an arrow pointing down is a layering
violation: the script lists any, and exits 1 when there is one or when the core's folders include
each other in a cycle.
"""
import argparse
import collections
import os
import re
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
INCLUDE = re.compile(r'#include\s+"((?:core|ui|app)/(?:[a-z_]+/)*)[a-z_0-9]+\.h"')


def folder_of(path):
    """'core/front/front.h' -> 'core/front'; 'ui/main_window.h' -> 'ui'."""
    parts = path.strip('/').split('/')
    return '/'.join(parts[:2]) if len(parts) > 2 else parts[0]


def core_layers():
    """The core's folders in layer order, as core/CMakeLists.txt declares them."""
    text = open(os.path.join(ROOT, 'core', 'CMakeLists.txt')).read()
    return ['core/' + name for name in re.findall(r'^frontmesh_core_layer\((\w+)', text, re.M)]


def edges():
    counts = collections.Counter()
    for top in ('core', 'ui', 'app'):
        for directory, _, files in os.walk(os.path.join(ROOT, top)):
            for name in files:
                if not name.endswith(('.h', '.cpp')):
                    continue
                path = os.path.join(directory, name)
                source = folder_of(os.path.relpath(path, ROOT))
                for match in INCLUDE.finditer(open(path, errors='replace').read()):
                    target = folder_of(match.group(1) + 'x.h')
                    if target != source:
                        counts[(source, target)] += 1
    return counts


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    parser.add_argument('--svg', help='render the graph to this SVG file with dot')
    args = parser.parse_args()

    layers = core_layers()
    rank = {folder: i for i, folder in enumerate(layers)}
    counts = edges()
    upward = [(a, b) for (a, b) in counts if a in rank and b in rank and rank[b] > rank[a]]
    unknown = sorted({f for edge in counts for f in edge if f.startswith('core/') and f not in rank})

    lines = ['digraph includes {', '  rankdir=BT; node [shape=box, style=filled, fontname="Sans"];',
             '  edge [color="#888888", fontname="Sans", fontsize=9];']
    lines.append('  subgraph cluster_core { label="core/ in layers: each includes only layers above it (the lowest, geometry, on top)"; '
                 'color="#4477aa";')
    for folder in layers:
        lines.append(f'    "{folder}" [fillcolor="#cfe0f3"];')
    lines.append('  }')
    ui_rooms = sorted({f for edge in counts for f in edge if f.startswith('ui')})
    lines.append('  subgraph cluster_ui { label="ui/ (rooms)"; color="#aa7744";')
    for folder in ui_rooms:
        lines.append(f'    "{folder}" [fillcolor="#f3e3cf"];')
    lines.append('  }')
    for folder in sorted({f for edge in counts for f in edge if f.startswith('app')}):
        lines.append(f'  "{folder}" [fillcolor="#dfefdf"];')
    # The core's layers one above the other: invisible arrows keep them in order.
    for lower, upper in zip(layers, layers[1:]):
        lines.append(f'  "{upper}" -> "{lower}" [style=invis];')
    for (a, b), n in sorted(counts.items()):
        if a.startswith('core/') and b.startswith('core/'):
            style = 'color=red, penwidth=2' if (a, b) in upward else ''
        elif a.startswith(('ui', 'app')) and b.startswith('core/'):
            continue  # every room uses the core: the arrows would hide the rest
        else:
            style = ''
        lines.append(f'  "{a}" -> "{b}" [label="{n}"{", " + style if style else ""}];')
    lines.append('}')
    dot = '\n'.join(lines) + '\n'

    if args.svg:
        subprocess.run(['dot', '-Tsvg', '-o', args.svg], input=dot, text=True, check=True)
    else:
        sys.stdout.write(dot)
    for a, b in upward:
        print(f'include_graph: {a} includes {b}, a higher layer ({counts[(a, b)]}x)',
              file=sys.stderr)
    for folder in unknown:
        print(f'include_graph: {folder} is in no layer of core/CMakeLists.txt', file=sys.stderr)
    return 1 if upward or unknown else 0


if __name__ == '__main__':
    sys.exit(main())
