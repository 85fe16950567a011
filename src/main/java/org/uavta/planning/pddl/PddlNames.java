package org.uavta.planning.pddl;

import java.util.HashMap;
import java.util.HashSet;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;

/**
 * Sanitised PDDL names and the model ids they stand for. PDDL names are letters, digits,
 * {@code -} and {@code _}, start with a letter, and are compared without case (LPG-td prints
 * them in upper case).
 */
final class PddlNames {

    private final Map<String, String> idByName = new HashMap<>();
    private final Map<String, String> nameById = new HashMap<>();
    private final Set<String> used = new HashSet<>();

    /** The PDDL name for an id of the given kind, made once and unique. */
    String name(String kind, String id) {
        String key = kind + "\u0000" + id;
        String existing = nameById.get(key);
        if (existing != null) {
            return existing;
        }
        String base = sanitise(id);
        String n = base;
        for (int i = 2; used.contains(n); i++) {
            n = base + "_" + i;
        }
        used.add(n);
        nameById.put(key, n);
        idByName.put(kind + "\u0000" + n, id);
        return n;
    }

    /** The id a PDDL name of that kind stands for. */
    Optional<String> id(String kind, String pddlName) {
        return Optional.ofNullable(idByName.get(kind + "\u0000" + pddlName.toLowerCase(Locale.ROOT)));
    }

    static String sanitise(String id) {
        StringBuilder sb = new StringBuilder();
        for (char c : id.toLowerCase(Locale.ROOT).toCharArray()) {
            sb.append((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' ? c : '-');
        }
        if (sb.length() == 0 || !(sb.charAt(0) >= 'a' && sb.charAt(0) <= 'z')) {
            sb.insert(0, 'x');
        }
        return sb.toString();
    }
}
