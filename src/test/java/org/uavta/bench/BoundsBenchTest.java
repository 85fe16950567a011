package org.uavta.bench;

import static org.assertj.core.api.Assertions.assertThat;

import java.io.PrintWriter;
import java.io.StringWriter;
import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.TestScenarios;
import org.uavta.planning.LowerBound;
import org.uavta.planning.SolveLimits;

/** The bounds table: per instance the proven bound, the gap to the best plan, and whether that is proven optimal. */
class BoundsBenchTest {

    @Test
    void eachRowGivesTheBoundTheGapAndWhetherTheBestIsProvenOptimal() throws Exception {
        List<BenchInstance> instances = BenchInstances.load(TestScenarios.path("mapping").getParent(), List.of("grid-25", "mapping"));
        StringWriter w = new StringWriter();
        boolean ok = BoundsBench.table(instances, SolveLimits.iterations(300, 1), List.of(), java.time.Duration.ZERO,
                new PrintWriter(w));
        assertThat(ok).as(w.toString()).isTrue();
        List<String> lines = w.toString().lines().toList();
        assertThat(lines.get(0)).contains("bound").contains("gap").contains("optimal");
        assertThat(lines).hasSize(2 + instances.size());
        for (int i = 0; i < instances.size(); i++) {
            String[] cells = lines.get(2 + i).split("\\|");
            BenchInstance in = instances.get(i);
            assertThat(cells[1].trim()).isEqualTo(in.name());
            double run = Double.parseDouble(cells[5].trim());
            double bound = Double.parseDouble(cells[6].trim());
            double best = Math.min(run, in.bestKnown().orElse(Double.POSITIVE_INFINITY));
            // the printed bound is the bound, below the best plan, and the gap is theirs
            assertThat(bound).isCloseTo(LowerBound.of(in.problem()).value(), org.assertj.core.data.Offset.offset(0.01));
            assertThat(bound).isPositive().isLessThanOrEqualTo(best);
            // without an exact solver its cells are empty
            assertThat(cells[7].trim()).isEqualTo("-");
            // the gap is the embedded planner's plan of this run to the bound
            assertThat(Double.parseDouble(cells[9].replace("%", "").trim())).isCloseTo(100 * (run - bound) / run,
                    org.assertj.core.data.Offset.offset(0.01));
            assertThat(cells[10].trim()).isEqualTo(bound >= best - 1e-6 * best ? (run <= best + 1e-3 ? "yes" : "best") : "no");
        }
    }
}
