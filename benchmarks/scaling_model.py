#!/usr/bin/python3
"""A strong/weak-scaling model of wetdem on a cluster (issue #6, point 5), from measured costs.

Per step and rank, with n = N / P particles per rank:
    compute   t_c = n * t_p                               t_p: measured cost per particle-step on one core
    ghosts    g   = c * n^(2/3)                           c: ghosts per n^(2/3) (surface of a compact subdomain)
    halo      t_h = m * alpha + 2 * g * b / beta          m messages (one per neighbour rank, send + receive
                                                          overlap), b bytes per ghost update, alpha latency,
                                                          beta bandwidth (send and receive share the link)
    reduce    t_r = 2 * ceil(log2 P) * alpha              the one MAX allreduce per step (rebuild test)
    wet       t_w = m * alpha                             one bridge-reconciliation message per neighbour
    step time t   = t_c * imbalance + t_h + t_r (+ t_w)   nothing overlapped (a bound)
Efficiency = n * t_p / t. Rebuilds (every ~10-20 steps, a few % of a step) and output are left out.

    scaling_model.py [--pair-cost S] [--ghost-coefficient C] [--latency S] [--bandwidth B/S] ...
prints a Markdown table for N in {1e6, 1e8} and P in {64, 1024}, dry and wet.
"""
import argparse
import math


def step_time(n_particles, ranks, a, wet):
    n = n_particles / ranks
    compute = n * a.pair_cost * (a.wet_cost if wet else 1.0)
    ghosts = a.ghost_coefficient * n ** (2.0 / 3.0)
    halo = a.neighbours * a.latency + 2.0 * ghosts * a.bytes_per_ghost / a.bandwidth
    reduce = 2.0 * math.ceil(math.log2(ranks)) * a.latency
    liquid = a.neighbours * a.latency if wet else 0.0
    total = compute * a.imbalance + halo + reduce + liquid
    return n, ghosts, compute, halo + reduce + liquid, total


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--pair-cost", type=float, default=2.0e-7,
                   help="s per particle-step on one core, dry (default: 1 / 5e6, the 1-rank drum on this machine)")
    p.add_argument("--wet-cost", type=float, default=1.1, help="wet / dry cost per particle-step (default 1.1)")
    p.add_argument("--ghost-coefficient", type=float, default=7.5,
                   help="ghosts per rank / n^(2/3) (default 7.5: a cube cut on all six faces, shell of one cell "
                        "= 1.2 d at packing 0.6; the thin paper drum on 8 ranks measured 4.7)")
    p.add_argument("--bytes-per-ghost", type=float, default=80.0, help="bytes of one ghost update (x, v, omega, film)")
    p.add_argument("--neighbours", type=int, default=26, help="neighbour ranks of a compact 3-D subdomain")
    p.add_argument("--latency", type=float, default=2.0e-6, help="MPI latency, s (default 2 us: InfiniBand HDR)")
    p.add_argument("--bandwidth", type=float, default=10.0e9, help="link bandwidth, bytes/s (default 10 GB/s)")
    p.add_argument("--imbalance", type=float, default=1.05, help="max/mean particles per rank (default 1.05)")
    p.add_argument("--steps", type=float, default=4.0e6, help="steps of one run (default 4e6: 10 s at 2.5 us)")
    a = p.parse_args()

    print(f"Assumed: t_p = {a.pair_cost:.3g} s per particle-step (wet x {a.wet_cost}), c = {a.ghost_coefficient}, "
          f"{a.bytes_per_ghost:.0f} B per ghost, {a.neighbours} neighbours, latency {a.latency * 1e6:.1f} us, "
          f"bandwidth {a.bandwidth / 1e9:.1f} GB/s, imbalance {a.imbalance}.\n")
    print("| N | ranks | liquid | particles/rank | ghosts/rank | compute us/step | comm us/step | efficiency | "
          "particle-steps/s | one run of %.0e steps |" % a.steps)
    print("|---|---|---|---|---|---|---|---|---|---|")
    for n_particles in (1e6, 1e8):
        for ranks in (64, 1024):
            for wet in (False, True):
                n, ghosts, compute, comm, total = step_time(n_particles, ranks, a, wet)
                ideal = n * a.pair_cost * (a.wet_cost if wet else 1.0)
                run_hours = a.steps * total / 3600.0
                print(f"| {n_particles:.0e} | {ranks} | {'wet' if wet else 'dry'} | {n:,.0f} | {ghosts:,.0f} | "
                      f"{compute * 1e6:,.0f} | {comm * 1e6:,.0f} | {100 * ideal / total:.0f} % | "
                      f"{n_particles / total:.2e} | {run_hours:,.1f} h |")


if __name__ == "__main__":
    main()
