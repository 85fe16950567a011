package org.uavta.planning;

import org.uavta.planning.lns.NativeBackend;
import org.uavta.planning.lns.NativeOptions;

class Sweep {
    public static void main(String[] args) {
        double t0 = Double.parseDouble(args[0]);
        double noise = Double.parseDouble(args[1]);
        double frac = Double.parseDouble(args[2]);
        long iters = Long.parseLong(args[3]);
        NativeOptions o = new NativeOptions(2, 60, frac, 10, noise, t0, t0 / 100, 400, 0.0, 25, 200);
        for (int a = 4; a < args.length; a++) {
            PlanningProblem p = TestProblems.firstPlanning(args[a]).interrupting();
            StringBuilder sb = new StringBuilder(args[a]);
            long t = System.nanoTime();
            for (long seed = 1; seed <= 6; seed++) {
                var r = (PlanningOutcome.Solved) new NativeBackend(o, System::nanoTime).solve(p, SolveLimits.iterations(iters, seed));
                sb.append(String.format(" %.2f", r.metric()));
            }
            System.out.println(sb + String.format("  (%d ms)", (System.nanoTime() - t) / 1_000_000));
        }
    }
}
