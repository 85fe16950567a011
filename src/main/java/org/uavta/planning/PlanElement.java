package org.uavta.planning;

import java.util.Objects;

import org.uavta.model.Point;

/**
 * One step of a vehicle's plan, in plan-relative seconds: a task, a move or a wait
 * (thesis 6.2).
 */
public sealed interface PlanElement permits PlanElement.TaskStep, PlanElement.Move, PlanElement.Wait {

    /** Where the vehicle is when the element starts. */
    Point from();

    /** Where the vehicle is when the element ends. */
    Point to();

    /** Start, plan-relative seconds. */
    double start();

    /** Duration in seconds, &ge; 0. */
    double duration();

    /** End, plan-relative seconds. */
    default double end() {
        return start() + duration();
    }

    /**
     * The heading the next task step of {@code route} from index {@code from} on (after waits)
     * starts with: a flight's direction; NaN (any) for a step in place (a visit, a track), or
     * when a move or the route's end comes first.
     */
    static double nextTaskHeading(java.util.List<PlanElement> route, int from) {
        for (int k = from; k < route.size(); k++) {
            PlanElement e = route.get(k);
            if (e instanceof TaskStep s) {
                return s.from().distanceTo(s.to()) > 0 ? s.from().headingTo(s.to()) : Double.NaN;
            }
            if (!(e instanceof Wait)) {
                break;
            }
        }
        return Double.NaN;
    }

    /**
     * The flight that wait {@code k} of a route waits for: the next element, when it is a task
     * step that starts where the wait is and flies to another place; empty for any other wait.
     * Where a fixed-wing flies such a wait ({@link org.uavta.planning.travel.Approach}) is decided
     * on it, by the way-points and by the estimate of where the vehicle is alike.
     */
    static java.util.Optional<TaskStep> flightAfterWait(java.util.List<PlanElement> route, int k) {
        if (!(route.get(k) instanceof Wait w) || k + 1 >= route.size() || !(route.get(k + 1) instanceof TaskStep f)
                || f.from().distanceTo(f.to()) <= 1e-6 || f.from().distanceTo(w.at()) > 1e-6) {
            return java.util.Optional.empty();
        }
        return java.util.Optional.of(f);
    }

    private static void check(double start, double duration, Point from, Point to) {
        Objects.requireNonNull(from, "from");
        Objects.requireNonNull(to, "to");
        if (!Double.isFinite(start) || !(duration >= 0) || !Double.isFinite(duration)) {
            throw new IllegalArgumentException("plan element needs a finite start and a duration >= 0, got start "
                    + start + ", duration " + duration);
        }
    }

    /**
     * Doing an elementary task: a flight from {@code from} to {@code to} (its direction), a
     * visit or a track at {@code from} = {@code to}.
     *
     * @param taskId the task
     */
    record TaskStep(String taskId, Point from, Point to, double start, double duration) implements PlanElement {
        public TaskStep {
            Objects.requireNonNull(taskId, "taskId");
            check(start, duration, from, to);
        }
    }

    /** Moving between two places along the travel model at v_opt. */
    record Move(Point from, Point to, double start, double duration) implements PlanElement {
        public Move {
            check(start, duration, from, to);
        }
    }

    /** Waiting at a place (a hover or a loiter circle). */
    record Wait(Point at, double start, double duration) implements PlanElement {
        public Wait {
            check(start, duration, at, at);
        }

        @Override
        public Point from() {
            return at;
        }

        @Override
        public Point to() {
            return at;
        }
    }
}
