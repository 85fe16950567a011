package org.uavta.planning.pddl;

import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.Map;

/** An atom or a list; PDDL is read lower case, comments ({@code ;} to the line's end) dropped. */
record SExpr(String atom, List<SExpr> list) {

    boolean isList() {
        return list != null;
    }

    String head() {
        return isList() && !list.isEmpty() && !list.get(0).isList() ? list.get(0).atom() : "";
    }

    @Override
    public String atom() {
        if (atom == null) {
            throw new PddlValidator.UnreadableException("expected a name or number, found " + this);
        }
        return atom;
    }

    @Override
    public List<SExpr> list() {
        if (list == null) {
            throw new PddlValidator.UnreadableException("expected a list, found " + atom);
        }
        return list;
    }

    /** The text of this atom or list with each parameter replaced by its binding. */
    String ground(Map<String, String> bind) {
        if (!isList()) {
            return bind.getOrDefault(atom, atom);
        }
        StringBuilder sb = new StringBuilder("(");
        for (int i = 0; i < list.size(); i++) {
            sb.append(i == 0 ? "" : " ").append(list.get(i).ground(bind));
        }
        return sb.append(')').toString();
    }

    @Override
    public String toString() {
        return ground(Map.of());
    }

    static SExpr parse(String text) {
        List<String> tokens = new ArrayList<>();
        StringBuilder cur = new StringBuilder();
        boolean comment = false;
        for (int i = 0; i < text.length(); i++) {
            char c = text.charAt(i);
            if (comment) {
                comment = c != '\n';
                continue;
            }
            if (c == ';' || c == '(' || c == ')' || Character.isWhitespace(c)) {
                if (cur.length() > 0) {
                    tokens.add(cur.toString().toLowerCase(Locale.ROOT));
                    cur.setLength(0);
                }
                comment = c == ';';
                if (c == '(' || c == ')') {
                    tokens.add(String.valueOf(c));
                }
            } else {
                cur.append(c);
            }
        }
        if (cur.length() > 0) {
            tokens.add(cur.toString().toLowerCase(Locale.ROOT));
        }
        int[] at = {0};
        SExpr e = read(tokens, at);
        if (at[0] != tokens.size()) {
            throw new PddlValidator.UnreadableException("text after the definition: " + tokens.get(at[0]));
        }
        return e;
    }

    private static SExpr read(List<String> tokens, int[] at) {
        if (at[0] >= tokens.size()) {
            throw new PddlValidator.UnreadableException("the text ends inside a list");
        }
        String t = tokens.get(at[0]++);
        if (t.equals(")")) {
            throw new PddlValidator.UnreadableException("a ')' without its '('");
        }
        if (!t.equals("(")) {
            return new SExpr(t, null);
        }
        List<SExpr> items = new ArrayList<>();
        while (true) {
            if (at[0] >= tokens.size()) {
                throw new PddlValidator.UnreadableException("the text ends inside a list");
            }
            if (tokens.get(at[0]).equals(")")) {
                at[0]++;
                return new SExpr(null, List.copyOf(items));
            }
            items.add(read(tokens, at));
        }
    }
}
