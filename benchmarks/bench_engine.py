"""Engine speed alone: µs per scalar evaluation and evaluations/s on a batch.

The two reference systems of ``fuzzy_diag.benchmarks.reference_systems`` (a 21-rule
T–S table of the paper's Table 1 shape, a 9-rule Mamdani system of Table 8's shape),
fuzzy-diag only; ``fuzzy-diag bench`` measures everything, peers included.

    python benchmarks/bench_engine.py [--repeat 7] [--batch 100000]
"""

from __future__ import annotations

import argparse

from fuzzy_diag.benchmarks.reference_systems import MAMDANI_INPUTS, TS_TERMS, mamdani9, samples, ts21
from fuzzy_diag.benchmarks.timing import seconds_once, seconds_per_call


def bench(name: str, fis, inputs: dict, batch: int, repeat: int) -> None:
    arrays = samples(inputs, batch)
    point = {k: float(v[0]) for k, v in arrays.items()}
    one = seconds_per_call(lambda: fis.evaluate(point), repeats=repeat)
    many = seconds_once(lambda: fis.evaluate(arrays), repeats=repeat)
    print(f"{name:<38} {one * 1e6:>8.1f} µs/eval {batch / many:>14,.0f} evals/s (batch {batch:,})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--batch", type=int, default=100_000)
    args = parser.parse_args()
    bench("21-rule T-S (Table 1 shape)", ts21(), TS_TERMS, args.batch, args.repeat)
    bench("9-rule Mamdani, exact centroid", mamdani9(exact=True), MAMDANI_INPUTS, args.batch, args.repeat)
    bench("9-rule Mamdani, 101-point centroid", mamdani9(resolution=101, exact=False), MAMDANI_INPUTS, args.batch, args.repeat)


if __name__ == "__main__":
    main()
