package org.uavta.planning.lns;

/**
 * The latest and the second latest end over a solution's non-empty routes: the makespan of the
 * other routes, for any route, in constant time.
 *
 * @param max    the latest end (0 when every route is empty)
 * @param second the second latest end
 * @param argmax the route that ends latest, -1 for none
 */
record RouteEnds(double max, double second, int argmax) {

    /** The ends of {@code s}'s routes. */
    static RouteEnds of(Solution s) {
        double m1 = 0;
        double m2 = 0;
        int arg = -1;
        for (int i = 0; i < s.routes.length; i++) {
            Route r = s.routes[i];
            if (r.n == 0) {
                continue;
            }
            if (r.endTime > m1) {
                m2 = m1;
                m1 = r.endTime;
                arg = i;
            } else if (r.endTime > m2) {
                m2 = r.endTime;
            }
        }
        return new RouteEnds(m1, m2, arg);
    }

    /** The latest end of the routes other than {@code route}. */
    double without(int route) {
        return route == argmax ? second : max;
    }
}
