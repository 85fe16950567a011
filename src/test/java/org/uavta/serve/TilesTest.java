package org.uavta.serve;

import static org.assertj.core.api.Assertions.assertThat;
import static org.assertj.core.api.Assertions.assertThatThrownBy;

import java.util.List;

import org.junit.jupiter.api.Test;
import org.uavta.model.Point;
import org.uavta.scenario.GeoFrame;
import org.uavta.scenario.WorldBounds;

/** Which slippy-map tiles lie under a world placed on the Earth, and where. */
class TilesTest {

    static final GeoFrame PRAGUE = GeoFrame.DEFAULT;

    @Test
    void theTilesCoverTheWorldEdgeToEdgeAboutSixAcross() {
        WorldBounds w = WorldBounds.THESIS;
        List<Tiles.Tile> tiles = Tiles.covering(w, PRAGUE, Tiles.OSM);
        assertThat(tiles).isNotEmpty().hasSizeLessThanOrEqualTo(Tiles.MAX_TILES);
        long across = tiles.stream().mapToInt(Tiles.Tile::x).distinct().count();
        assertThat(across).isBetween(4L, 9L);
        for (Point corner : List.of(Point.of(w.xMin(), w.yMin()), Point.of(w.xMax(), w.yMax()), Point.of(w.xMin(), w.yMax()),
                Point.of(w.xMax(), w.yMin()), Point.of(0, 0))) {
            assertThat(tiles).as("a tile under %s", corner).anyMatch(t -> t.nw().x() <= corner.x() && corner.x() <= t.se().x()
                    && t.se().y() <= corner.y() && corner.y() <= t.nw().y());
        }
        for (Tiles.Tile t : tiles) {
            double width = t.se().x() - t.nw().x();
            double height = t.nw().y() - t.se().y();
            // Web Mercator tiles are squares on the ground at their latitude
            assertThat(height / width).as("tile %d/%d", t.x(), t.y()).isBetween(0.98, 1.02);
            assertThat(t.url()).isEqualTo("https://tile.openstreetmap.org/" + t.z() + "/" + t.x() + "/" + t.y() + ".png");
            // the neighbour to the east starts where this one ends
            tiles.stream().filter(u -> u.y() == t.y() && u.x() == t.x() + 1).findFirst()
                    .ifPresent(u -> assertThat(u.nw().x()).isCloseTo(t.se().x(), org.assertj.core.data.Offset.offset(1.0)));
        }
    }

    /** Prague's centre (50.0755 N, 14.4378 E) lies in OpenStreetMap's tile 14/8849/5551 (12/2212/1387). */
    @Test
    void theOriginLiesInItsKnownTile() {
        WorldBounds small = new WorldBounds(-4000, 4000, -3000, 3000);
        int z = Tiles.zoom(small, PRAGUE, 6);
        assertThat(z).isEqualTo(14);
        Tiles.Tile under = Tiles.covering(small, PRAGUE, Tiles.OSM).stream()
                .filter(t -> t.nw().x() <= 0 && 0 <= t.se().x() && t.se().y() <= 0 && 0 <= t.nw().y()).findFirst().orElseThrow();
        assertThat(under.z()).isEqualTo(14);
        assertThat(under.x()).isEqualTo(8849);
        assertThat(under.y()).isEqualTo(5551);
    }

    @Test
    void aTemplateNeedsHttpAndItsThreePlaces() {
        assertThat(Tiles.checkTemplate("http://127.0.0.1:9/t/{z}/{x}/{y}.png")).isNotNull();
        assertThatThrownBy(() -> Tiles.checkTemplate("file:///etc/{z}/{x}/{y}")).hasMessageContaining("starts with http");
        assertThatThrownBy(() -> Tiles.checkTemplate("https://a/{z}/{x}.png")).hasMessageContaining("needs {y}");
    }
}
