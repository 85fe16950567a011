package org.uavta.report;

import java.awt.Color;
import java.util.List;

/**
 * Colours that tell UAVs and missions apart at a glance: Tableau 10, then ten darker or more
 * saturated ones of other hues, so that a fleet of 20 has no colour twice.
 */
public final class Palette {

    public static final List<Color> COLORS = List.of(new Color(0x4E79A7), new Color(0xF28E2B), new Color(0xE15759), new Color(0x76B7B2),
            new Color(0x59A14F), new Color(0xEDC948), new Color(0xB07AA1), new Color(0xFF9DA7), new Color(0x9C755F), new Color(0xBAB0AC),
            new Color(0x2F4B7C), new Color(0xA05195), new Color(0xD45087), new Color(0x665191), new Color(0xFFA600), new Color(0x003F5C),
            new Color(0xBCBD22), new Color(0x17BECF), new Color(0x6B8E23), new Color(0x8B0000));

    private Palette() {
    }

    public static Color color(int i) {
        return COLORS.get(Math.floorMod(i, COLORS.size()));
    }

    public static Color light(Color c, int alpha) {
        return new Color(c.getRed(), c.getGreen(), c.getBlue(), alpha);
    }
}
