package org.uavta.model;

/**
 * A mission that would decompose into more elementary tasks than the operation allows
 * ({@link Constants#maxTasksPerMission()}, {@link Constants#maxTasksPerOperation()}). It is
 * thrown before anything is built or added, so a refused mission leaves the model as it was.
 */
public final class MissionTooLargeException extends IllegalArgumentException {

    private final String missionId;
    private final String field;
    private final long tasks;
    private final long limit;

    /**
     * @param missionId the mission
     * @param field     the mission's input field that makes it large ({@code spacing}, {@code rez},
     *                  {@code period}, {@code area}), for messages that name the JSON path
     * @param tasks     how many tasks it would make (at least)
     * @param limit     the limit it breaks
     * @param message   the whole message
     */
    public MissionTooLargeException(String missionId, String field, long tasks, long limit, String message) {
        super(message);
        this.missionId = missionId;
        this.field = field;
        this.tasks = tasks;
        this.limit = limit;
    }

    /** Refusal of a mission over the per-mission limit; {@code why} says what makes it large. */
    public static MissionTooLargeException perMission(String missionId, String field, long tasks, Constants c, String why) {
        return new MissionTooLargeException(missionId, field, tasks, c.maxTasksPerMission(), "mission " + missionId + " would make "
                + (tasks == Long.MAX_VALUE ? "more than " + Long.MAX_VALUE : tasks) + " tasks (" + why + "); at most "
                + c.maxTasksPerMission() + " are allowed per mission (constants.maxTasksPerMission)");
    }

    /** The mission. */
    public String missionId() {
        return missionId;
    }

    /** The input field that makes it large. */
    public String field() {
        return field;
    }

    /** How many tasks it would make. */
    public long tasks() {
        return tasks;
    }

    /** The limit it breaks. */
    public long limit() {
        return limit;
    }
}
