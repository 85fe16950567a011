package org.uavta.model;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;
import static org.assertj.core.api.Assertions.within;

import org.junit.jupiter.api.Test;

class WindTest {

    /** 10 m/s from the west: the air moves east. */
    private static final Wind WEST = Wind.of(10, 270);

    @Test
    void aWindIsGivenByWhereItBlowsFromClockwiseFromNorth() {
        assertThat(WEST.x()).isCloseTo(10, within(1e-9));
        assertThat(WEST.y()).isCloseTo(0, within(1e-9));
        Wind north = Wind.of(5, 0);
        assertThat(north.x()).isCloseTo(0, within(1e-9));
        assertThat(north.y()).isCloseTo(-5, within(1e-9));
    }

    @Test
    void groundSpeedIsTheAirspeedPlusTheTailwindAndLessTheCrosswindsShare() {
        assertThat(WEST.groundSpeed(20, 0)).isCloseTo(30, within(1e-9));
        assertThat(WEST.groundSpeed(20, Math.PI)).isCloseTo(10, within(1e-9));
        assertThat(WEST.groundSpeed(20, Math.PI / 2)).isCloseTo(Math.sqrt(300), within(1e-9));
        assertThat(WEST.groundSpeed(10, Math.PI)).isNaN();
        assertThat(WEST.groundSpeed(9, Math.PI / 2)).isNaN();
        assertThat(Wind.CALM.groundSpeed(12, 1.234)).isEqualTo(12);
    }

    @Test
    void theCrabHeadingKeepsTheGroundTrackOnCourse() {
        for (double chi = -3; chi <= 3; chi += 0.25) {
            double psi = WEST.heading(20, chi);
            double gx = 20 * Math.cos(psi) + WEST.x();
            double gy = 20 * Math.sin(psi) + WEST.y();
            assertThat(Math.atan2(gy, gx)).as("course %f", chi).isCloseTo(Math.atan2(Math.sin(chi), Math.cos(chi)), within(1e-9));
            assertThat(Math.hypot(gx, gy)).isCloseTo(WEST.groundSpeed(20, chi), within(1e-9));
            assertThat(WEST.airspeedFor(WEST.groundSpeed(20, chi), chi)).isCloseTo(20, within(1e-9));
        }
    }

    @Test
    void aWindOutOfRangeIsRejectedNamingTheValue() {
        assertThatThrownBy(() -> Wind.of(-1, 0)).hasMessageContaining("-1");
        assertThatThrownBy(() -> Wind.of(5, 360)).hasMessageContaining("360");
        assertThatThrownBy(() -> new Wind(5, 0, Double.NaN)).hasMessageContaining("NaN");
        assertThat(Wind.of(3, 90)).hasToString("3.0 m/s from 90 deg");
    }
}
