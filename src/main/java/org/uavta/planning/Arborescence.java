package org.uavta.planning;

import java.util.Arrays;

/**
 * The minimum spanning arborescence (Chu-Liu/Edmonds): the least total cost of giving every
 * node one parent, a root or another node, with no cycle. O(n^3) on a dense matrix.
 */
final class Arborescence {

    private Arborescence() {
    }

    /**
     * @param fromRoot cost of the root as node i's parent ({@code +inf}: not allowed)
     * @param cost     {@code cost[u][v]}: of u as v's parent ({@code +inf}: not allowed; the diagonal is ignored)
     * @return the least cost, {@code +inf} if some node can have no parent
     */
    static double minCost(double[] fromRoot, double[][] cost) {
        double[][] w = weights(fromRoot, cost);
        int size = w.length;
        double total = 0;
        int[] alive = new int[size];
        for (int i = 0; i < size; i++) {
            alive[i] = i;
        }
        int count = size;
        while (true) {
            // each live node but the root takes its cheapest parent
            double[] in = new double[size];
            int[] pre = new int[size];
            for (int k = 1; k < count; k++) {
                int v = alive[k];
                in[v] = Double.POSITIVE_INFINITY;
                for (int q = 0; q < count; q++) {
                    int u = alive[q];
                    if (u != v && w[u][v] < in[v]) {
                        in[v] = w[u][v];
                        pre[v] = u;
                    }
                }
                if (!Double.isFinite(in[v])) {
                    return Double.POSITIVE_INFINITY;
                }
            }
            int cycleAt = cycle(alive, count, pre);
            if (cycleAt < 0) {
                for (int k = 1; k < count; k++) {
                    total += in[alive[k]];
                }
                return total;
            }
            // contract the cycle into its node cycleAt
            boolean[] onCycle = new boolean[size];
            int x = cycleAt;
            do {
                onCycle[x] = true;
                total += in[x];
                x = pre[x];
            } while (x != cycleAt);
            count = contract(w, alive, count, in, onCycle, cycleAt);
        }
    }

    /** The weights of the graph: node 0 is the root, nodes 1..n the given ones ({@code +inf}: no arc). */
    private static double[][] weights(double[] fromRoot, double[][] cost) {
        int n = fromRoot.length;
        double[][] w = new double[n + 1][n + 1];
        for (double[] row : w) {
            Arrays.fill(row, Double.POSITIVE_INFINITY);
        }
        for (int i = 0; i < n; i++) {
            w[0][i + 1] = fromRoot[i];
            for (int j = 0; j < n; j++) {
                if (i != j) {
                    w[i + 1][j + 1] = cost[i][j];
                }
            }
        }
        return w;
    }

    /** A node on a cycle of the parents chosen ({@code pre}) among the live nodes, or -1 for none. */
    private static int cycle(int[] alive, int count, int[] pre) {
        int[] mark = new int[pre.length];
        Arrays.fill(mark, -1);
        for (int k = 1; k < count; k++) {
            int v = alive[k];
            int x = v;
            while (x != 0 && mark[x] == -1) {
                mark[x] = v;
                x = pre[x];
            }
            if (x != 0 && mark[x] == v) {
                return x;
            }
        }
        return -1;
    }

    /**
     * Contracts the cycle into its node {@code cycleAt}: the arcs into the cycle cost what they
     * save against the parent each of its nodes chose, those out of it the cheapest; the other
     * nodes of the cycle leave the live ones. How many are live then.
     */
    private static int contract(double[][] w, int[] alive, int count, double[] in, boolean[] onCycle, int cycleAt) {
        for (int q = 0; q < count; q++) {
            int u = alive[q];
            if (onCycle[u]) {
                continue;
            }
            double toCycle = Double.POSITIVE_INFINITY;
            double fromCycle = Double.POSITIVE_INFINITY;
            for (int r = 0; r < count; r++) {
                int c = alive[r];
                if (onCycle[c]) {
                    toCycle = Math.min(toCycle, w[u][c] - in[c]);
                    fromCycle = Math.min(fromCycle, w[c][u]);
                }
            }
            w[u][cycleAt] = toCycle;
            w[cycleAt][u] = fromCycle;
        }
        int kept = 0;
        for (int q = 0; q < count; q++) {
            int u = alive[q];
            if (!onCycle[u] || u == cycleAt) {
                alive[kept++] = u;
            }
        }
        return kept;
    }
}
