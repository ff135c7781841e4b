"""Engine speed: µs per scalar evaluation and evaluations/s on a 100,000-sample batch.

Two reference systems of the paper's shapes, written inline so the benchmark does not
depend on the shipped rule files: a 21-rule T–S table (Table 1: 3 × 7) and a 9-rule
Mamdani system (Table 8) with a 1001-point centroid. Medians of repeated runs.

    python benchmarks/bench_engine.py [--repeat 7] [--batch 100000]
"""

from __future__ import annotations

import argparse
import statistics
import time

import numpy as np

import fuzzyspec

TS_21 = """
schema_version: 1
name: ts21
type: takagi_sugeno
constants: {L1: 2, L2: 4, L3: 7, L4: 10, L5: 14, L6: 20}
inputs:
  theta:
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:
      HN: {shape: left_shoulder, a: -60, b: -40}
      MN: {shape: triangle, a: -60, b: -40, c: -20}
      SN: {shape: triangle, a: -40, b: -20, c: 0}
      Z: {shape: triangle, a: -20, b: 0, c: 20}
      SP: {shape: triangle, a: 0, b: 20, c: 40}
      MP: {shape: triangle, a: 20, b: 40, c: 60}
      HP: {shape: right_shoulder, a: 40, b: 60}
  delta:
    range: {min: 0, max: 180}
    terms:
      S: {shape: left_shoulder, a: 20, b: 45}
      M: {shape: triangle, a: 20, b: 45, c: 90}
      L: {shape: right_shoulder, a: 45, b: 90}
outputs:
  steering: {}
tables:
  - name: Table 1
    output: steering
    columns: {input: theta, terms: [Z, SP, SN, MP, MN, HP, HN]}
    rows:
      - {when: {delta: L}, cells: {Z: 0, SP: L1, SN: -L1, MP: L2, MN: -L2, HP: L3, HN: -L3}}
      - {when: {delta: M}, cells: {Z: 0, SP: L3, SN: -L3, MP: L4, MN: -L4, HP: L5, HN: -L5}}
      - {when: {delta: S}, cells: {Z: 0, SP: L4, SN: -L4, MP: L5, MN: -L5, HP: L6, HN: -L6}}
"""

MAMDANI_9 = """
schema_version: 1
name: mamdani9
type: mamdani
on_no_rule_fired: {action: default, value: 0}
inputs:
  breached:
    range: {min: 0, max: 1.5}
    terms:
      E: {shape: left_shoulder, a: 0.3, b: 0.6}
      PC: {shape: triangle, a: 0.3, b: 0.6, c: 1.0}
      S: {shape: right_shoulder, a: 0.6, b: 1.0}
  trend:
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:
      Recede: {shape: triangle, a: -90, b: 0, c: 90}
      Approach: {shape: triangle, a: 90, b: 180, c: 270}
  block:
    range: {min: -180, max: 180}
    circular: {period: 360}
    terms:
      Block: {shape: triangle, a: -90, b: 0, c: 90}
      NoBlock: {shape: triangle, a: 0, b: 180, c: 360}
outputs:
  necessity:
    range: {min: 0, max: 1}
    terms:
      Low: {shape: triangle, a: 0, b: 0, c: 0.35}
      Med: {shape: triangle, a: 0.15, b: 0.4, c: 0.65}
      High: {shape: triangle, a: 0.4, b: 0.65, c: 0.9}
      VeryHigh: {shape: triangle, a: 0.65, b: 1, c: 1}
    defuzzifier: {method: centroid, resolution: 1001}
rules:
  - {if: {breached: S}, then: {necessity: Low}}
  - {if: {breached: PC, trend: Approach, block: Block}, then: {necessity: High}}
  - {if: {breached: PC, trend: Approach, block: NoBlock}, then: {necessity: Med}}
  - {if: {breached: PC, trend: Recede, block: Block}, then: {necessity: Med}}
  - {if: {breached: PC, trend: Recede, block: NoBlock}, then: {necessity: Low}}
  - {if: {breached: E, trend: Approach, block: Block}, then: {necessity: VeryHigh}}
  - {if: {breached: E, trend: Approach, block: NoBlock}, then: {necessity: High}}
  - {if: {breached: E, trend: Recede, block: Block}, then: {necessity: Med}}
  - {if: {breached: E, trend: Recede, block: NoBlock}, then: {necessity: Low}}
"""


def median_seconds(fn, repeat: int, number: int) -> float:
    times = []
    for _ in range(repeat):
        start = time.perf_counter()
        for _ in range(number):
            fn()
        times.append((time.perf_counter() - start) / number)
    return statistics.median(times)


def bench(name: str, fis: fuzzyspec.FuzzySystem, sample, batch: int, repeat: int) -> None:
    rng = np.random.default_rng(0)
    point = {k: float(v[0]) for k, v in sample(rng, 1).items()}
    arrays = sample(rng, batch)
    scalar = median_seconds(lambda: fis.evaluate(point), repeat, 2000)
    batched = median_seconds(lambda: fis.evaluate(arrays), repeat, 1)
    print(f"{name:<34} {scalar * 1e6:>10.1f} µs/eval {batch / batched:>14,.0f} evals/s (batch {batch:,})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--repeat", type=int, default=7)
    parser.add_argument("--batch", type=int, default=100_000)
    args = parser.parse_args()
    ts = fuzzyspec.loads(TS_21, "ts21")
    mamdani = fuzzyspec.loads(MAMDANI_9, "mamdani9")
    bench("21-rule T-S (Table 1 shape)", ts,
          lambda r, n: {"theta": r.uniform(-180, 180, n), "delta": r.uniform(0, 180, n)}, args.batch, args.repeat)
    bench("9-rule Mamdani (1001-pt centroid)", mamdani,
          lambda r, n: {"breached": r.uniform(0, 1.5, n), "trend": r.uniform(-180, 180, n), "block": r.uniform(-180, 180, n)},
          args.batch, args.repeat)


if __name__ == "__main__":
    main()
