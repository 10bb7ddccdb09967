"""Writes the scale-out benchmark's records (distributed.py's JSON) as the table between the
markers of docs/scale-out.md.

usage: /usr/bin/python3 scale_out_table.py BENCH.json DOC.md
"""

import json
import sys

BEGIN = "<!-- scale-out table: ./scripts/bench --scale-out writes it -->"
END = "<!-- end of the scale-out table -->"


def table(records):
    lines = [
        "| points | ranks | set-up: clusters | set-up: projectors | frame: clusters | "
        "frame: projectors | bytes sent per frame (per rank) | at set-up | peak memory per rank |",
        "|---:|---:|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for r in records:
        lines.append(
            f"| {r['points']:,} | {r['ranks']} | {r['setup_clusters_s']:.2f} s | "
            f"{r['setup_projectors_s']:.2f} s | {r['frame_clusters_ms']:.1f} ms | "
            f"{r['frame_projectors_ms']:.1f} ms | {r['bytes_per_frame_per_rank'] / 1e3:,.0f} KB | "
            f"{r['setup_bytes_per_rank'] / 1e3:,.0f} KB | {r['peak_rss_mb_per_rank']:,.0f} MB |")
    return "\n".join(lines)


def main():
    records = json.load(open(sys.argv[1]))
    doc = open(sys.argv[2]).read()
    begin, end = doc.index(BEGIN), doc.index(END)
    doc = doc[:begin + len(BEGIN)] + "\n" + table(records) + "\n" + doc[end:]
    with open(sys.argv[2], "w") as f:
        f.write(doc)


main()
