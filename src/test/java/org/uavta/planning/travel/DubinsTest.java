package org.uavta.planning.travel;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.within;

import java.io.IOException;
import java.nio.file.Files;
import java.util.ArrayList;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.model.Point;

/**
 * The shortest Dubins paths against an independent implementation ({@code fixtures/dubins/},
 * 2000 oriented pairs from the Dubins-Curves C library): every length within 1e-6 relative, the
 * same word wherever the best two words differ by more than 1e-9 m; and the path sampled along
 * its way ends at the goal pose.
 *
 * <p>The file prints its inputs rounded (coordinates to 6 decimals, headings to 9, rho to 4) and
 * its lengths were computed from the unrounded values: 65 of the 2000 lengths differ from ours by
 * up to 4.9e-6 relative. For those the test asks that the reference length lies within the
 * lengths of the inputs moved by half a unit of their last printed digit, which holds for all.
 */
class DubinsTest {

    @Test
    void everyReferencePairHasTheSameLengthAndWord() throws IOException {
        List<String> lines = Files.readAllLines(TestScenarios.fixtures().resolve("dubins/reference.csv"));
        List<String> bad = new ArrayList<>();
        int wordsChecked = 0;
        int rounded = 0;
        for (String line : lines.subList(1, lines.size())) {
            String[] f = line.split(",");
            Dubins.Pose a = new Dubins.Pose(Double.parseDouble(f[0]), Double.parseDouble(f[1]), Double.parseDouble(f[2]));
            Dubins.Pose b = new Dubins.Pose(Double.parseDouble(f[3]), Double.parseDouble(f[4]), Double.parseDouble(f[5]));
            double rho = Double.parseDouble(f[6]);
            double want = Double.parseDouble(f[7]);
            Dubins.Path p = Dubins.shortest(a, b, rho);
            if (Math.abs(p.length() - want) > 1e-6 * Math.max(1, want)) {
                rounded++;
                if (!withinInputRounding(a, b, rho, want)) {
                    bad.add(line + " -> " + p.length() + " " + p.word());
                }
                continue;
            }
            // the word, where no other word is within 1e-9 m of the best
            double second = Double.POSITIVE_INFINITY;
            for (Dubins.Word w : Dubins.Word.values()) {
                if (w != p.word()) {
                    second = Math.min(second, lengthOf(a, b, rho, w));
                }
            }
            if (second - p.length() > 1e-9) {
                wordsChecked++;
                if (!p.word().name().equals(f[8])) {
                    bad.add(line + " -> word " + p.word());
                }
            }
        }
        assertThat(bad).as("pairs that differ").isEmpty();
        assertThat(rounded).as("lengths off by the inputs' rounding").isLessThan(100);
        assertThat(wordsChecked).isGreaterThan(1850);
    }

    /** Whether {@code want} lies within the lengths of the inputs moved by half a unit of their last printed digit. */
    private static boolean withinInputRounding(Dubins.Pose a, Dubins.Pose b, double rho, double want) {
        double lo = Double.POSITIVE_INFINITY;
        double hi = 0;
        for (double dr : new double[]{-5e-5, 5e-5}) {
            for (double dh : new double[]{-5e-10, 5e-10}) {
                for (double dx : new double[]{-5e-7, 5e-7}) {
                    double l = Dubins.length(new Dubins.Pose(a.x() + dx, a.y(), a.heading() + dh),
                            new Dubins.Pose(b.x() - dx, b.y(), b.heading() - dh), rho + dr);
                    lo = Math.min(lo, l);
                    hi = Math.max(hi, l);
                }
            }
        }
        return want >= lo - 1e-6 && want <= hi + 1e-6;
    }

    /** The length of one word's path, or infinity when it has none. */
    private static double lengthOf(Dubins.Pose a, Dubins.Pose b, double rho, Dubins.Word w) {
        Dubins.Path best = Dubins.shortestOfWord(a, b, rho, w);
        return best == null ? Double.POSITIVE_INFINITY : best.length();
    }

    @Test
    void handWorkedCases() {
        assertThat(Dubins.length(new Dubins.Pose(0, 0, 0), new Dubins.Pose(100, 0, 0), 10)).isCloseTo(100, within(1e-9));
        assertThat(Dubins.length(new Dubins.Pose(0, 0, 0), new Dubins.Pose(0, 20, Math.PI), 10)).isCloseTo(10 * Math.PI, within(1e-9));
        // a U-turn at the end of a mapping strip, the next strip 60 m north: a half circle needs 2 rho = 60 m
        assertThat(Dubins.shortest(new Dubins.Pose(0, 0, 0), new Dubins.Pose(0, 60, Math.PI), 30).word()).isEqualTo(Dubins.Word.LSL);
    }

    @Test
    void aGoalDeadAheadIsAStraightLineWhateverTheRounding() {
        for (int k = 0; k < 1000; k++) {
            double h = k * 0.0061;
            double len = 10 + k;
            Dubins.Pose a = new Dubins.Pose(3.3, -7.1, h);
            Dubins.Pose b = new Dubins.Pose(3.3 + len * Math.cos(h), -7.1 + len * Math.sin(h), Math.atan2(Math.sin(h), Math.cos(h)));
            assertThat(Dubins.length(a, b, 28.65)).as("heading %s", h).isCloseTo(len, within(1e-6));
        }
    }

    @Test
    void toAPointWithAnyHeadingIsTheShortestOverEveryHeading() {
        java.util.SplittableRandom r = new java.util.SplittableRandom(4);
        for (int k = 0; k < 300; k++) {
            Dubins.Pose a = new Dubins.Pose(r.nextDouble(-200, 200), r.nextDouble(-200, 200), r.nextDouble(-Math.PI, Math.PI));
            double rho = r.nextDouble(5, 40);
            // every other point within four radii, where the shortest path may be two turns (CC) or the point inside a turning circle
            Point b = k % 2 == 0 ? Point.of(r.nextDouble(-200, 200), r.nextDouble(-200, 200))
                    : Point.of(a.x() + r.nextDouble(-4, 4) * rho, a.y() + r.nextDouble(-4, 4) * rho);
            double sampled = Double.POSITIVE_INFINITY;
            for (int i = 0; i < 3600; i++) {
                sampled = Math.min(sampled, Dubins.length(a, new Dubins.Pose(b.x(), b.y(), i * 2 * Math.PI / 3600), rho));
            }
            double free = Dubins.toPoint(a, b, rho);
            // never longer than the best of 3600 headings, and shorter only by what the sampling misses
            assertThat(free).as("pair %d", k).isLessThanOrEqualTo(sampled + 1e-6).isGreaterThanOrEqualTo(sampled - 0.01 * rho);
            assertThat(Dubins.fromPoint(b, new Dubins.Pose(a.x(), a.y(), a.heading() + Math.PI), rho)).isCloseTo(free, within(1e-9));
        }
    }

    @Test
    void aSampledPathRunsFromTheStartToTheGoalInStepsOfAtMostTheStep() {
        Dubins.Pose a = new Dubins.Pose(10, -20, 1.0);
        Dubins.Pose b = new Dubins.Pose(-150, 90, -2.5);
        Dubins.Path p = Dubins.shortest(a, b, 28.65);
        List<Point> pts = p.sample(5);
        assertThat(pts.get(0).distanceTo(a.point())).isLessThan(1e-9);
        assertThat(pts.get(pts.size() - 1).distanceTo(b.point())).isLessThan(1e-6);
        assertThat(p.at(p.length()).heading()).isCloseTo(Dubins.mod2pi(-2.5), within(1e-9));
        double walked = 0;
        for (int i = 1; i < pts.size(); i++) {
            double step = pts.get(i - 1).distanceTo(pts.get(i));
            assertThat(step).isLessThanOrEqualTo(5 + 1e-9);
            walked += step;
        }
        assertThat(walked).isCloseTo(p.length(), within(0.01 * p.length()));
    }
}
