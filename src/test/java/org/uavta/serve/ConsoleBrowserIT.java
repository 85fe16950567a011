package org.uavta.serve;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import java.util.Optional;

import com.fasterxml.jackson.databind.JsonNode;
import com.fasterxml.jackson.databind.ObjectMapper;
import org.junit.jupiter.api.Assumptions;
import org.junit.jupiter.api.Test;
import org.openqa.selenium.By;
import org.openqa.selenium.OutputType;
import org.openqa.selenium.TakesScreenshot;
import org.openqa.selenium.WebDriver;
import org.openqa.selenium.WebElement;
import org.openqa.selenium.chrome.ChromeDriver;
import org.openqa.selenium.chrome.ChromeDriverService;
import org.openqa.selenium.chrome.ChromeOptions;
import org.openqa.selenium.interactions.Actions;
import org.openqa.selenium.support.ui.WebDriverWait;
import org.uavta.TestScenarios;
import org.uavta.control.ControllerConfig;
import org.uavta.planning.SolveLimits;
import org.uavta.planning.lns.NativeBackend;
import org.uavta.scenario.Scenario;
import org.uavta.scenario.ScenarioEvent;

/**
 * The console's page in a real headless Chromium: it shows the fleet, an operator draws a
 * mapping area with the mouse and adds it, a replanning gives its strips to the UAVs (on the map
 * and the plan's timeline), a measurement over a clicked polygon is added, the operator ends
 * them. Screenshots go to {@code target/}.
 */
class ConsoleBrowserIT {

    static final ObjectMapper JSON = new ObjectMapper();
    static final Path CHROMIUM = Path.of("/usr/bin/chromium");
    static final Path DRIVER = Path.of("/usr/bin/chromedriver");

    @Test
    void anOperatorDrawsAMappingAreaSeesItPlannedAndEndsIt() throws Exception {
        browse(TestScenarios.load("mapping"), null, (browser, base) -> {
            WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(20));
            wait.until(b -> b.findElements(By.cssSelector(".uav[data-vehicle]")).size() == 3);
            // the scenario's own mission M1 comes at 6 s: end it, so that the drawn one is what the UAVs fly
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("M1"));
            // the operation's clock runs
            wait.until(b -> b.findElement(By.id("clock")).getText().matches("t = \\d+\\.\\d s"));
            // ending asks first: answered no, the mission stays
            endMissionButCancel(browser, "M1");
            Thread.sleep(500);
            assertThat(get(base, "/api/missions").toString()).contains("\"M1\"");
            endMission(browser, "M1");
            shot(browser, "console-fleet.png");
            WebElement map = browser.findElement(By.id("map"));
            // drag a rectangle in the map's upper left quarter
            int w = map.getSize().getWidth();
            int h = map.getSize().getHeight();
            drag(browser, -w / 4, -h / 4, w / 8, h / 8);
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("M2"));
            // the log says what happened, not only its type
            wait.until(b -> b.findElement(By.id("log")).getText().contains("MissionAdded[at="));
            assertThat(browser.findElement(By.id("errors")).getText()).isEmpty();
            // a replanning gives the new strips to the UAVs: the plan holds M2's tasks, drawn on the map
            wait.until(b -> plan(base).toString().contains("\"M2."));
            wait.until(b -> !b.findElements(By.cssSelector("path.uav-planned")).isEmpty());
            wait.until(b -> !b.findElements(By.cssSelector("#timeline rect")).isEmpty());
            shot(browser, "console-planned.png");
            // each vehicle's line links its mission for an autopilot; the page's own credential fetches it
            wait.until(b -> String.valueOf(((org.openqa.selenium.JavascriptExecutor) b).executeAsyncScript(
                    "const done = arguments[arguments.length - 1]; const a = document.querySelector('#fleetList a.mission');"
                    + " fetch(a.href).then(r => r.text()).then(done).catch(e => done('error ' + e));")).contains("\"fileType\" : \"Plan\""));
            // a measurement over a polygon clicked corner by corner
            new org.openqa.selenium.support.ui.Select(browser.findElement(By.id("kind"))).selectByValue("measurement");
            new org.openqa.selenium.support.ui.Select(browser.findElement(By.id("shape"))).selectByValue("poly");
            int[][] corners = {{w / 10, -h / 10}, {w / 4, -h / 10}, {w / 4, h / 10}, {w / 6, h / 6}};
            for (int[] c : corners) {
                new Actions(browser).moveToElement(map, c[0], c[1]).click().perform();
            }
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("ME1"));
            assertThat(browser.findElement(By.id("errors")).getText()).isEmpty();
            new org.openqa.selenium.support.ui.Select(browser.findElement(By.id("kind"))).selectByValue("mapping");
            endMission(browser, "ME1");
            endMission(browser, "M2");
            wait.until(b -> !b.findElement(By.id("missionList")).getText().contains("M2"));
            // a field that is not a number is named as such, and nothing is sent
            browser.findElement(By.cssSelector("#fields input[data-name='rez']")).clear();
            browser.findElement(By.cssSelector("#fields input[data-name='rez']")).sendKeys("fine");
            drag(browser, 0, 0, 40, 40);
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("errors")).getText().equals("rez: not a number (\"fine\")"));
            // a bad mission's errors come back beside the form
            browser.findElement(By.cssSelector("#fields input[data-name='rez']")).clear();
            browser.findElement(By.cssSelector("#fields input[data-name='rez']")).sendKeys("-1");
            drag(browser, 0, 0, 40, 40);
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("errors")).getText().contains("$.rez"));
        });
    }

    /**
     * A hostile page on another port of this machine, opened in the same browser after the
     * console (so its token cookie is there): its scripts' no-cors posts and its form post are
     * refused, and nothing changes in the operation.
     */
    @Test
    void aHostilePageOnAnotherPortCannotCommandTheFleet() throws Exception {
        browse(TestScenarios.load("mapping"), null, (browser, base) -> {
            String evil = "{\\\"id\\\": \\\"EVIL\\\", \\\"type\\\": \\\"mapping\\\", \\\"area\\\": [0, 0, 100, 100], \\\"rez\\\": 0.2}";
            String html = "<!DOCTYPE html><html><body><iframe name=sink></iframe>"
                    + "<form id=f method=POST enctype=text/plain target=sink action='" + base + "/api/missions'>"
                    + "<input name='{\"id\": \"EVIL2\", \"type\": \"mapping\", \"area\": [0, 0, 100, 100], \"rez\": 0.2, \"x\": \"' value='\"}'></form>"
                    + "<script>"
                    + "Promise.allSettled(["
                    + "fetch('" + base + "/api/missions', {method: 'POST', mode: 'no-cors', credentials: 'include',"
                    + " headers: {'Content-Type': 'text/plain'}, body: \"" + evil + "\"}),"
                    + "fetch('" + base + "/api/missions', {method: 'POST', mode: 'no-cors', credentials: 'include',"
                    + " headers: {'Content-Type': 'application/json'}, body: \"" + evil + "\"}),"
                    + "fetch('" + base + "/api/vehicles/UAV_1/home', {method: 'POST', mode: 'no-cors', credentials: 'include'})"
                    + "]).then(() => { document.getElementById('f').submit(); setTimeout(() => document.title = 'done', 1500); });"
                    + "</script></body></html>";
            com.sun.net.httpserver.HttpServer hostile = com.sun.net.httpserver.HttpServer.create(
                    new java.net.InetSocketAddress("127.0.0.1", 0), 0);
            hostile.createContext("/", ex -> {
                byte[] b = html.getBytes(java.nio.charset.StandardCharsets.UTF_8);
                ex.getResponseHeaders().add("Content-Type", "text/html; charset=utf-8");
                ex.sendResponseHeaders(200, b.length);
                ex.getResponseBody().write(b);
                ex.close();
            });
            hostile.start();
            try {
                browser.get("http://127.0.0.1:" + hostile.getAddress().getPort() + "/");
                new WebDriverWait(browser, Duration.ofSeconds(30)).until(b -> "done".equals(b.getTitle()));
            } finally {
                hostile.stop(0);
            }
            assertThat(get(base, "/api/missions").findValuesAsText("id")).doesNotContain("EVIL", "EVIL2");
            assertThat(get(base, "/api/fleet").toString()).doesNotContain("home");
            // and the console's own page, opened again by its address, still commands it
            browser.get(base + "/");
            new WebDriverWait(browser, Duration.ofSeconds(20)).until(b -> !b.findElements(By.cssSelector(".uav[data-vehicle]")).isEmpty());
            assertThat(browser.findElement(By.id("auth")).isDisplayed()).isFalse();
        });
    }

    /**
     * The thesis' replan experiment by hand: the patrol of scenarios/replan.json flies, and the
     * operator adds the tracking T1 by clicking its target on the map (where the scenario puts it,
     * with its speeds and 40 s to reach it): a replanning gives it to a UAV, which reaches the
     * target and tracks it.
     */
    @Test
    void theReplanExperimentByHandAddsTheTrackingByAClick() throws Exception {
        browse(patrolOnly(), null, (browser, base) -> {
            WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(30));
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("P1"));
            wait.until(b -> plan(base).toString().contains("\"P1."));
            // well into the patrol, as on a loaded machine: the form counts from the operation's clock, not the page's last refresh
            wait.until(b -> get(base, "/api/world").path("now").asLong() >= 25_000);
            new org.openqa.selenium.support.ui.Select(browser.findElement(By.id("kind"))).selectByValue("tracking");
            // as the thesis' T1: 15 m/s, to be reached within 40 s
            for (String[] f : new String[][]{{"vMin", "15"}, {"vMax", "15"}, {"deadline in s", "40"}}) {
                WebElement in = browser.findElement(By.cssSelector("#fields input[data-name='" + f[0] + "']"));
                in.clear();
                in.sendKeys(f[1]);
            }
            // held to its UAV by a weight of its own; the priority left to the tracking's default
            browser.findElement(By.id("stability")).sendKeys("6");
            click(browser, 300, -200);
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("tracking"));
            assertThat(browser.findElement(By.id("errors")).getText()).isEmpty();
            JsonNode missions = get(base, "/api/missions");
            JsonNode tracking = null;
            for (JsonNode m : missions) {
                if (m.path("kind").asText().equals("tracking")) {
                    tracking = m;
                }
            }
            assertThat(tracking).isNotNull();
            assertThat(tracking.path("stability").asDouble()).isEqualTo(6.0);
            assertThat(tracking.path("priority").asDouble()).isEqualTo(10.0);
            // the click lands within a pixel or two of the target
            assertThat(tracking.path("geometry").get(0).get(0).asDouble()).isCloseTo(300, org.assertj.core.data.Offset.offset(8.0));
            assertThat(tracking.path("geometry").get(0).get(1).asDouble()).isCloseTo(-200, org.assertj.core.data.Offset.offset(8.0));
            // 40 s from when it was added, not from when the page was loaded
            assertThat(tracking.path("deadline").asLong() - tracking.path("addedAt").asLong())
                    .as("deadline after addition, ms").isBetween(36_000L, 40_000L);
            String id = tracking.path("id").asText();
            wait.until(b -> b.findElement(By.id("replans")).getText().lines().count() >= 2);
            try {
                wait.until(b -> b.findElement(By.id("fleetList")).getText().contains("tracking " + id));
            } catch (org.openqa.selenium.TimeoutException e) {
                shot(browser, "console-replan-by-hand-failed.png");
                throw new AssertionError("no UAV tracks " + id + ": fleet " + get(base, "/api/fleet") + ", replannings "
                        + get(base, "/api/replannings") + ", tasks " + get(base, "/api/tasks"), e);
            }
            shot(browser, "console-replan-by-hand.png");
        });
    }

    /**
     * A tracking no UAV can reach by its deadline raises an alert in words (missed or left out, with
     * the task), which the operator dismisses; each vehicle's status line says its state, speed,
     * endurance and reserve.
     */
    @Test
    void aTaskThatCannotBeDoneInTimeRaisesAnAlert() throws Exception {
        browse(patrolOnly(), null, (browser, base) -> {
            WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(30));
            wait.until(b -> plan(base).toString().contains("\"P1."));
            wait.until(b -> b.findElement(By.id("fleetList")).getText().matches("(?s).*(flying|idle).*m/s, \\d+ s left \\(reserve \\d+ s\\).*"));
            new org.openqa.selenium.support.ui.Select(browser.findElement(By.id("kind"))).selectByValue("tracking");
            for (String[] f : new String[][]{{"vMin", "15"}, {"vMax", "15"}, {"deadline in s", "2"}}) {
                WebElement in = browser.findElement(By.cssSelector("#fields input[data-name='" + f[0] + "']"));
                in.clear();
                in.sendKeys(f[1]);
            }
            click(browser, 900, 550);
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("tracking"));
            By alert = By.cssSelector("#alerts div[data-type='TasksMissed'], #alerts div[data-type='TasksLeftOut']");
            wait.until(b -> !b.findElements(alert).isEmpty());
            WebElement shown = browser.findElements(alert).get(0);
            assertThat(shown.getText()).matches("(?s).*\\d+\\.\\d s \\d+ task\\(s\\) (missed|left out of the plan).*T\\d.*");
            shot(browser, "console-alert.png");
            int before = browser.findElements(By.cssSelector("#alerts div")).size();
            shown.findElement(By.tagName("button")).click();
            wait.until(b -> b.findElements(By.cssSelector("#alerts div")).size() < before
                    || b.findElements(By.cssSelector("#alerts div")).size() == 8);
        });
    }

    /**
     * The map at two window sizes: the whole world fits, missions and UAVs are labelled, the
     * zoom buttons zoom (the scale bar says so), a drag pans, the cursor's place reads in metres
     * and in longitude/latitude; a screenshot of each size.
     */
    @Test
    void theMapFitsZoomsPansAndLabelsAtTwoSizes() throws Exception {
        browse(TestScenarios.load("mapping"), null, (browser, base) -> {
            WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(20));
            org.openqa.selenium.JavascriptExecutor js = (org.openqa.selenium.JavascriptExecutor) browser;
            wait.until(b -> b.findElement(By.id("missionList")).getText().contains("M1"));
            // planned: the paths the plan sent are drawn, and the first strips are flown
            wait.until(b -> !b.findElements(By.cssSelector("path.uav-planned")).isEmpty());
            wait.until(b -> !b.findElements(By.cssSelector("path.uav-task[data-status='done']")).isEmpty());
            // a reload keeps the flown tracks: they come from the server, not from the positions since the page opened
            browser.navigate().refresh();
            long opened = System.nanoTime();
            wait.until(b -> ((Number) js.executeScript("return Math.max(0, ...Object.values(trackLines).map(l => l.getLatLngs().length));"))
                    .intValue() > 30);
            assertThat((System.nanoTime() - opened) / 1e9).as("tracks drawn before 30 positions (6 s at 5 Hz) could come").isLessThan(6);
            for (int[] size : new int[][]{{1280, 800}, {1600, 600}}) {
                browser.manage().window().setSize(new org.openqa.selenium.Dimension(size[0], size[1]));
                js.executeScript("map.invalidateSize(); fitWorld();");
                Thread.sleep(400);
                WebElement map = browser.findElement(By.id("map"));
                double[] corners = {((Number) js.executeScript("return sx(world.xMin);")).doubleValue(),
                    ((Number) js.executeScript("return sx(world.xMax);")).doubleValue(),
                    ((Number) js.executeScript("return sy(world.yMax);")).doubleValue(),
                    ((Number) js.executeScript("return sy(world.yMin);")).doubleValue()};
                String at = size[0] + "x" + size[1];
                assertThat(corners[0]).as(at + ": west edge in view").isGreaterThanOrEqualTo(0);
                assertThat(corners[1]).as(at + ": east edge in view").isLessThanOrEqualTo(map.getSize().getWidth());
                assertThat(corners[2]).as(at + ": north edge in view").isGreaterThanOrEqualTo(0);
                assertThat(corners[3]).as(at + ": south edge in view").isLessThanOrEqualTo(map.getSize().getHeight());
                // the labels, read in the page at once (a refresh draws them again)
                wait.until(b -> ((java.util.List<?>) js.executeScript("return Array.from(document.querySelectorAll("
                        + "'.leaflet-tooltip.label')).map(e => e.textContent);")).containsAll(java.util.List.of("M1 mapping", "UAV_1", "UAV_2", "UAV_3")));
                shot(browser, "console-" + at + ".png");
                String scale = browser.findElement(By.cssSelector(".leaflet-control-scale-line")).getText();
                double zoom = ((Number) js.executeScript("return map.getZoom();")).doubleValue();
                browser.findElement(By.cssSelector(".leaflet-control-zoom-in")).click();
                wait.until(b -> ((Number) js.executeScript("return map.getZoom();")).doubleValue() > zoom);
                wait.until(b -> !b.findElement(By.cssSelector(".leaflet-control-scale-line")).getText().equals(scale));
                double x0 = ((Number) js.executeScript("return map.getCenter().lng;")).doubleValue();
                new Actions(browser).moveToElement(map, 0, 0).clickAndHold().moveByOffset(60, 0).moveByOffset(60, 0).release().perform();
                wait.until(b -> ((Number) js.executeScript("return map.getCenter().lng;")).doubleValue() < x0 - 1);
                new Actions(browser).moveToElement(map, 10, 10).perform();
                wait.until(b -> b.findElement(By.id("cursor")).getText().matches("x -?\\d+\\.\\d m, y -?\\d+\\.\\d m · \\d+\\.\\d{6} N, \\d+\\.\\d{6} E.*"));
            }
        });
    }

    /**
     * The operator draws a no-fly zone and removes it (asked first), sets t_rep (a number out of
     * range refused in the page), moves a UAV's home by a click and sends it home (asked first).
     */
    @Test
    void zonesSettingsAndVehicleActionsFromThePage() throws Exception {
        browse(patrolOnly(), null, (browser, base) -> {
            WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(30));
            wait.until(b -> plan(base).toString().contains("\"P1."));
            new org.openqa.selenium.support.ui.Select(browser.findElement(By.id("kind"))).selectByValue("zone");
            drag(browser, -200, -150, 60, 40);
            browser.findElement(By.id("add")).click();
            wait.until(b -> b.findElement(By.id("zoneList")).getText().contains("Z1 active"));
            assertThat(browser.findElements(By.cssSelector("path.uav-zone"))).isNotEmpty();
            assertThat(browser.findElement(By.id("errors")).getText()).isEmpty();
            // the list is drawn again as events come: a button gone stale is looked up again
            wait.until(b -> {
                try {
                    b.findElement(By.cssSelector("#zoneList li button")).click();
                    return true;
                } catch (org.openqa.selenium.StaleElementReferenceException e) {
                    return false;
                }
            });
            org.openqa.selenium.Alert ask = wait.until(org.openqa.selenium.support.ui.ExpectedConditions.alertIsPresent());
            assertThat(ask.getText()).startsWith("Remove no-fly zone Z1?");
            ask.accept();
            wait.until(b -> !b.findElement(By.id("zoneList")).getText().contains("Z1 active"));

            WebElement tRep = browser.findElement(By.id("tRep"));
            tRep.clear();
            tRep.sendKeys("900");
            browser.findElement(By.id("applySettings")).click();
            wait.until(b -> b.findElement(By.id("settingsNote")).getText().equals("tRep: 900 out of range [0, 600]"));
            tRep.clear();
            tRep.sendKeys("12");
            browser.findElement(By.id("applySettings")).click();
            wait.until(b -> b.findElement(By.id("settingsNote")).getText().startsWith("applied"));
            assertThat(get(base, "/api/settings").path("tRep").asDouble()).isEqualTo(12.0);

            // the wind: a bad direction said by the server, a good one set and planned for
            WebElement from = browser.findElement(By.id("windFrom"));
            WebElement speed = browser.findElement(By.id("windSpeed"));
            speed.clear();
            speed.sendKeys("4");
            from.clear();
            from.sendKeys("400");
            browser.findElement(By.id("applyWind")).click();
            wait.until(b -> b.findElement(By.id("windNote")).getText().startsWith("$.from: "));
            from.clear();
            from.sendKeys("250");
            browser.findElement(By.id("applyWind")).click();
            wait.until(b -> b.findElement(By.id("windNote")).getText().startsWith("set"));
            assertThat(get(base, "/api/wind").path("from").asDouble()).isEqualTo(250.0);

            WebElement uav = browser.findElement(By.cssSelector("#fleetList li[data-vehicle='UAV_2']"));
            uav.findElements(By.tagName("button")).stream().filter(x -> x.getText().equals("set home")).findFirst().orElseThrow().click();
            wait.until(b -> b.findElement(By.id("homeHint")).getText().contains("UAV_2"));
            click(browser, -300, 200);
            try {
                wait.until(b -> b.findElement(By.id("log")).getText().matches("(?s).*UAV_2 home set to \\(-(29\\d|30\\d)\\.\\d, (19\\d|20\\d)\\.\\d\\).*"));
            } catch (org.openqa.selenium.TimeoutException e) {
                throw new AssertionError("no home set: errors " + browser.findElement(By.id("errors")).getText() + "; hint "
                        + browser.findElement(By.id("homeHint")).getText() + "; log " + browser.findElement(By.id("log")).getText().lines().limit(3).toList(), e);
            }
            uav.findElements(By.tagName("button")).stream().filter(x -> x.getText().equals("send home")).findFirst().orElseThrow().click();
            org.openqa.selenium.Alert home = wait.until(org.openqa.selenium.support.ui.ExpectedConditions.alertIsPresent());
            assertThat(home.getText()).startsWith("Send UAV_2 home");
            home.accept();
            wait.until(b -> "going home".equals(b.findElement(By.cssSelector("#fleetList li[data-vehicle='UAV_2']")).getAttribute("data-state"))
                    || b.findElement(By.id("log")).getText().contains("VehicleSentHome"));
        });
    }

    /** Markup in a scenario's ids is shown as text on the map and in the lists, never made into elements. */
    @Test
    void markupInIdsIsShownAsText(@org.junit.jupiter.api.io.TempDir Path dir) throws Exception {
        Path file = dir.resolve("markup.json");
        Files.writeString(file, """
                {"name": "markup", "spawnAt": 0,
                 "fleet": [{"id": "U<b>1</b>", "type": "fast", "position": [0, 0]}],
                 "events": [{"at": 1000, "add": {"id": "M<i>1</i>", "type": "mapping", "area": [-300, -200, 300, 200], "rez": 0.2}}]}
                """);
        Scenario s = org.uavta.scenario.ScenarioLoader.load(file).orElseThrow();
        browse(s, null, (browser, base) -> {
            WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(20));
            // read in the page at once: the labels are drawn again as the operation goes on
            org.openqa.selenium.JavascriptExecutor js = (org.openqa.selenium.JavascriptExecutor) browser;
            String labels = "return Array.from(document.querySelectorAll('.leaflet-tooltip.label')).map(e => e.textContent);";
            wait.until(b -> js.executeScript(labels).toString().contains("M<i>1</i> mapping"));
            assertThat(js.executeScript(labels).toString()).contains("U<b>1</b>");
            assertThat(js.executeScript("return document.querySelectorAll('.leaflet-tooltip i, .leaflet-tooltip b, #missionList i,"
                    + " #fleetList b').length;")).isEqualTo(0L);
            assertThat(browser.findElement(By.id("missionList")).getText()).startsWith("M<i>1</i> mapping");
        });
    }

    /** A scenario placed on the Earth shows its map: the page draws the tiles (from a tile server on this machine) and their attribution. */
    @Test
    void aScenarioOnTheEarthShowsItsMapTiles() throws Exception {
        java.util.concurrent.atomic.AtomicInteger served = new java.util.concurrent.atomic.AtomicInteger();
        com.sun.net.httpserver.HttpServer tiles = com.sun.net.httpserver.HttpServer.create(
                new java.net.InetSocketAddress("127.0.0.1", 0), 0);
        byte[] png = tilePng();
        tiles.createContext("/t/", ex -> {
            served.incrementAndGet();
            ex.getResponseHeaders().add("Content-Type", "image/png");
            ex.sendResponseHeaders(200, png.length);
            try (var out = ex.getResponseBody()) {
                out.write(png);
            }
        });
        tiles.start();
        try {
            String template = "http://127.0.0.1:" + tiles.getAddress().getPort() + "/t/{z}/{x}/{y}.png";
            browse(TestScenarios.load("prague"), template, (browser, base) -> {
                WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(20));
                wait.until(b -> !b.findElements(By.cssSelector("img.uav-tile")).isEmpty());
                int drawn = browser.findElements(By.cssSelector("img.uav-tile")).size();
                assertThat(drawn).isEqualTo(get(base, "/api/tiles").size());
                wait.until(b -> served.get() >= drawn);
                assertThat(browser.findElement(By.id("attribution")).getText()).startsWith("map tiles: http://127.0.0.1:");
                shot(browser, "console-tiles.png");
            });
            // no tile server there: a plain background with the grid, and a note that says why
            browse(TestScenarios.load("prague"), "http://127.0.0.1:1/t/{z}/{x}/{y}.png", (browser, base) -> {
                WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(20));
                wait.until(b -> b.findElement(By.id("tileNote")).getText().matches("\\d+ of \\d+ map tiles could not be loaded from .*grid instead"));
                assertThat(browser.findElements(By.cssSelector(".leaflet-overlay-pane path")).size()).as("the grid and the world").isGreaterThan(4);
            });
        } finally {
            tiles.stop(0);
        }
    }

    /** The thesis' replan experiment without its tracking T1: the patrol alone, for the operator to add to. */
    private static Scenario patrolOnly() {
        Scenario replan = TestScenarios.load("replan");
        return new Scenario(replan.name(), replan.description(), replan.world(), replan.constants(), replan.spawnAt(),
                replan.fleet(), replan.events().stream().filter(e -> !(e instanceof ScenarioEvent.AddMission a
                        && a.mission().id().equals("T1"))).toList(), Optional.empty(), replan.origin());
    }

    /** Runs {@code body} against a live operation of {@code s} and its console (tiles from {@code tiles}, null: none) in headless Chromium. */
    private static void browse(Scenario s, String tiles, BrowserBody body) throws Exception {
        requireChromium();
        ControllerConfig cc = new ControllerConfig(15, SolveLimits.iterations(300, 1), org.uavta.planning.Objective.THESIS,
                org.uavta.planning.TravelModel.STRAIGHT_LINE, false, 40, 30, 1);
        try (LiveOperation op = new LiveOperation(s, new NativeBackend(), cc, 10);
             ConsoleServer server = new ConsoleServer(op, "127.0.0.1", 0, null, tiles)) {
            WebDriver browser = new ChromeDriver(service(), options());
            try {
                String base = "http://127.0.0.1:" + server.port();
                // the address `uavta serve` prints: it carries the token
                browser.get(base + "/?token=" + server.token());
                new WebDriverWait(browser, Duration.ofSeconds(20)).until(b -> !b.findElements(By.cssSelector(".uav[data-vehicle]")).isEmpty());
                body.run(browser, base);
            } finally {
                browser.quit();
            }
        }
    }

    @FunctionalInterface
    interface BrowserBody {
        void run(WebDriver browser, String base) throws Exception;
    }

    /** Drags a rectangle on the map from (x, y) pixels off its centre by (dx, dy), drawing on (a drag moves the map otherwise). */
    private static void drag(WebDriver browser, int x, int y, int dx, int dy) {
        WebElement draw = browser.findElement(By.id("draw"));
        if (draw.getText().equals("draw")) {
            draw.click();
        }
        new Actions(browser).moveToElement(browser.findElement(By.id("map")), x, y).clickAndHold().moveByOffset(dx / 2, dy / 2)
                .moveByOffset(dx - dx / 2, dy - dy / 2).release().perform();
    }

    /** Clicks the map at a point of the world (local metres), through the page's own projection. */
    private static void click(WebDriver browser, double x, double y) {
        WebElement map = browser.findElement(By.id("map"));
        @SuppressWarnings("unchecked")
        java.util.List<Number> px = (java.util.List<Number>) ((org.openqa.selenium.JavascriptExecutor) browser)
                .executeScript("return [sx(arguments[0]), sy(arguments[1])];", x, y);
        int dx = (int) Math.round(px.get(0).doubleValue() - map.getSize().getWidth() / 2.0);
        int dy = (int) Math.round(px.get(1).doubleValue() - map.getSize().getHeight() / 2.0);
        new Actions(browser).moveToElement(map, dx, dy).click().perform();
    }

    private static JsonNode get(String base, String path) {
        try (var in = new java.net.URL(base + path).openStream()) {
            return JSON.readTree(in);
        } catch (java.io.IOException e) {
            return JSON.nullNode();
        }
    }

    private static byte[] tilePng() throws java.io.IOException {
        java.awt.image.BufferedImage img = new java.awt.image.BufferedImage(256, 256, java.awt.image.BufferedImage.TYPE_INT_RGB);
        java.awt.Graphics2D g = img.createGraphics();
        g.setColor(new java.awt.Color(0xDDE8D0));
        g.fillRect(0, 0, 256, 256);
        g.setColor(new java.awt.Color(0x9AB08A));
        g.drawRect(0, 0, 255, 255);
        g.dispose();
        java.io.ByteArrayOutputStream out = new java.io.ByteArrayOutputStream();
        javax.imageio.ImageIO.write(img, "png", out);
        return out.toByteArray();
    }

    /**
     * Clicks a mission's end button and confirms; the list is redrawn as events come, so a button
     * gone stale is looked up again.
     */
    private static void endMission(WebDriver browser, String id) {
        clickEnd(browser, id);
        org.openqa.selenium.Alert ask = new WebDriverWait(browser, Duration.ofSeconds(10))
                .until(org.openqa.selenium.support.ui.ExpectedConditions.alertIsPresent());
        assertThat(ask.getText()).startsWith("End mission " + id + "?");
        ask.accept();
    }

    /** Clicks a mission's end button and answers no: the mission stays. */
    private static void endMissionButCancel(WebDriver browser, String id) {
        clickEnd(browser, id);
        new WebDriverWait(browser, Duration.ofSeconds(10)).until(org.openqa.selenium.support.ui.ExpectedConditions.alertIsPresent()).dismiss();
    }

    private static void clickEnd(WebDriver browser, String id) {
        new WebDriverWait(browser, Duration.ofSeconds(10)).until(b -> {
            try {
                for (WebElement li : b.findElements(By.cssSelector("#missionList li"))) {
                    if (li.getText().startsWith(id + " ")) {
                        li.findElement(By.tagName("button")).click();
                        return true;
                    }
                }
                return false;
            } catch (org.openqa.selenium.StaleElementReferenceException e) {
                return false;
            }
        });
    }

    private static JsonNode plan(String base) {
        return get(base, "/api/plan");
    }

    private static void requireChromium() {
        if (!Files.isExecutable(CHROMIUM) || !Files.isExecutable(DRIVER)) {
            if (System.getenv("CI") != null) {
                throw new AssertionError("chromium and chromium-driver are not installed: .ci/run must install them");
            }
            Assumptions.abort("chromium and chromium-driver not installed (apt-get install chromium chromium-driver)");
        }
    }

    private static ChromeOptions options() {
        return new ChromeOptions().setBinary(CHROMIUM.toString())
                .addArguments("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,900");
    }

    private static ChromeDriverService service() {
        return new ChromeDriverService.Builder().usingDriverExecutable(DRIVER.toFile()).usingAnyFreePort().build();
    }

    private static void shot(WebDriver b, String name) throws java.io.IOException {
        Path out = Path.of("target", name);
        Files.createDirectories(out.getParent());
        Files.write(out, ((TakesScreenshot) b).getScreenshotAs(OutputType.BYTES));
    }
}
