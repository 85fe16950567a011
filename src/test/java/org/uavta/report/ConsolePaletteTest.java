package org.uavta.report;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.InputStream;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;
import java.util.Locale;
import java.util.regex.Matcher;
import java.util.regex.Pattern;

import org.junit.jupiter.api.Test;

/** The console draws each UAV in the colour the reports give it: the page's palette is the reports' one, in order. */
class ConsolePaletteTest {

    @Test
    void thePageUsesTheReportsColoursInOrder() throws Exception {
        String page;
        try (InputStream in = ConsolePaletteTest.class.getResourceAsStream("/console/app.js")) {
            page = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        Matcher m = Pattern.compile("const colors = \\[([^\\]]*)\\]").matcher(page);
        assertThat(m.find()).isTrue();
        List<String> pageColours = new ArrayList<>();
        Matcher hex = Pattern.compile("\"#([0-9a-fA-F]{6})\"").matcher(m.group(1));
        while (hex.find()) {
            pageColours.add(hex.group(1).toLowerCase(Locale.ROOT));
        }
        List<String> report = Palette.COLORS.stream().map(c -> String.format(Locale.ROOT, "%06x", c.getRGB() & 0xFFFFFF)).toList();
        assertThat(pageColours).isEqualTo(report);
        // a fleet of 16 (operation-16) has no colour twice
        assertThat(new java.util.HashSet<>(report)).hasSizeGreaterThanOrEqualTo(16);
    }
}
