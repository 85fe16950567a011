package org.uavta.planning.backends;

import java.util.Locale;

/** Which planner to use. */
public enum BackendChoice {
    /** OPTIC if one is configured or on the PATH, else the embedded planner. */
    AUTO,
    /** The embedded planner. */
    NATIVE,
    /** OPTIC (a path must be given or found). */
    OPTIC,
    /** LPG-td (a path must be given or found). */
    LPG;

    /** The choice of that name, any case. */
    public static BackendChoice parse(String s) {
        try {
            return valueOf(s.toUpperCase(Locale.ROOT));
        } catch (IllegalArgumentException e) {
            throw new IllegalArgumentException("unknown planner \"" + s + "\" (known: auto, native, optic, lpg)", e);
        }
    }
}
