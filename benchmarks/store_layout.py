"""Print the layout of a results file (every dataset's path, dtype and shape, the attribute names) and,
with ``--csv``, write its per-trajectory table, so that files written by different engines or machines
can be compared with ``diff`` (shapes differ only in the trajectory and step counts).

    python benchmarks/store_layout.py results/full_factorial.h5 --csv metrics.csv > layout.txt
"""

from __future__ import annotations

import argparse

import h5py

from mjxbite import store


def layout(path: str) -> list[str]:
    """One line per group, dataset and attribute name, in file order."""
    lines: list[str] = []

    def visit(name: str, obj) -> None:
        if isinstance(obj, h5py.Dataset):
            lines.append(f"{name}  {obj.dtype}  {obj.shape}")
        else:
            lines.append(f"{name}/")
        lines.extend(f"{name}  @{key}" for key in sorted(obj.attrs))

    with h5py.File(path, "r") as fh:
        lines.extend(f"/  @{key}" for key in sorted(fh.attrs))
        fh.visititems(visit)
    return lines


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    parser.add_argument("results")
    parser.add_argument("--csv", help="write the per-trajectory table (parameters, metrics, status) here")
    args = parser.parse_args(argv)
    print("\n".join(layout(args.results)))
    if args.csv:
        frame = store.load(args.results)
        frame.to_csv(args.csv, index=False)
        print(f"{len(frame)} trajectories; status: {frame['status'].value_counts().to_dict()}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
