package org.uavta.report;

import java.awt.Color;
import java.util.List;

/** Colours that tell UAVs and missions apart at a glance (Tableau 10). */
public final class Palette {

    public static final List<Color> COLORS = List.of(new Color(0x4E79A7), new Color(0xF28E2B), new Color(0xE15759), new Color(0x76B7B2),
            new Color(0x59A14F), new Color(0xEDC948), new Color(0xB07AA1), new Color(0xFF9DA7), new Color(0x9C755F), new Color(0xBAB0AC));

    private Palette() {
    }

    public static Color color(int i) {
        return COLORS.get(Math.floorMod(i, COLORS.size()));
    }

    public static Color light(Color c, int alpha) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), alpha);
    }
}
