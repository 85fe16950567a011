package org.uavta.planning;

/**
 * What a replanning does to keep the plan being flown ("non-disruptive" replanning). The tasks
 * it keeps are those the plan being flown starts within {@code horizonSeconds} of the new
 * plan's start; for them the embedded planner's search charges, on top of the objective,
 * {@code moveWeight} s for each one it gives another vehicle and {@code shiftWeight} s for
 * each one it starts more than {@code shiftAfterSeconds} later than that plan did; after the
 * search it gives tasks back to their vehicles for at most {@code price} of the objective
 * (see {@link PlanningProblem#stability()}). Plans are reported by the objective alone; the
 * planner's choice between a replanning's two plans adds the charge each search minimised
 * ({@link Plan#stabilityCharge}). An earlier start is not charged: it is never worse for the operator, and
 * every task starts as early as its route allows.
 *
 * @param moveWeight        s of the objective per kept task given another vehicle (0: none)
 * @param shiftWeight       s of the objective per kept task that starts later than planned by more than
 *                          {@code shiftAfterSeconds} (0: none)
 * @param shiftAfterSeconds how much later than planned a kept task may start without a charge
 * @param horizonSeconds    how far after a new plan's start the kept tasks start in the plan being flown
 * @param price             share of the objective the planner may give up after its search to give kept tasks back
 *                          to their vehicles, in [0, 1] (0: none)
 */
public record Stability(double moveWeight, double shiftWeight, double shiftAfterSeconds, double horizonSeconds, double price) {

    /** Default {@link #horizonSeconds()}: a minute past a plan's start. */
    public static final double HORIZON_S = 60;

    /** Default {@link #shiftAfterSeconds()}: the churn report's threshold. */
    public static final double SHIFT_AFTER_S = 10;

    /** Nothing kept: the thesis' replanning from scratch. */
    public static final Stability NONE = new Stability(0, 0, SHIFT_AFTER_S, HORIZON_S, 0);

    public Stability {
        check("moveWeight", moveWeight);
        check("shiftWeight", shiftWeight);
        check("shiftAfterSeconds", shiftAfterSeconds);
        check("horizonSeconds", horizonSeconds);
        if (!(price >= 0 && price <= 1)) {
            throw new IllegalArgumentException("price (" + price + ") must be in [0, 1]");
        }
    }

    private static void check(String name, double v) {
        if (!(v >= 0) || !Double.isFinite(v)) {
            throw new IllegalArgumentException(name + " (" + v + ") must be finite and >= 0");
        }
    }

    /** A charge per task moved to another vehicle, within a horizon. */
    public static Stability moves(double weight, double horizonSeconds) {
        return new Stability(weight, 0, SHIFT_AFTER_S, horizonSeconds, 0);
    }

    /** Whether anything is kept. */
    public boolean any() {
        return moveWeight > 0 || shiftWeight > 0 || price > 0;
    }

    /** The same with another charge per task moved to another vehicle. */
    public Stability withMoveWeight(double w) {
        return new Stability(w, shiftWeight, shiftAfterSeconds, horizonSeconds, price);
    }

    /** The same with another charge per task started late, and its threshold. */
    public Stability withShift(double w, double afterSeconds) {
        return new Stability(moveWeight, w, afterSeconds, horizonSeconds, price);
    }

    /** The same with another horizon. */
    public Stability withHorizon(double seconds) {
        return new Stability(moveWeight, shiftWeight, shiftAfterSeconds, seconds, price);
    }

    /** The same with another price. */
    public Stability withPrice(double p) {
        return new Stability(moveWeight, shiftWeight, shiftAfterSeconds, horizonSeconds, p);
    }
}
