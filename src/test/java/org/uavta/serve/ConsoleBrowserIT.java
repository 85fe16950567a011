package org.uavta.serve;

import static org.assertj.core.api.Assertions.assertThat;

import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;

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
        if (!Files.isExecutable(CHROMIUM) || !Files.isExecutable(DRIVER)) {
            if (System.getenv("CI") != null) {
                throw new AssertionError("chromium and chromium-driver are not installed: .ci/run must install them");
            }
            Assumptions.abort("chromium and chromium-driver not installed (apt-get install chromium chromium-driver)");
        }
        ControllerConfig cc = new ControllerConfig(15, SolveLimits.iterations(300, 1), org.uavta.planning.Objective.THESIS,
                org.uavta.planning.TravelModel.STRAIGHT_LINE, false, 40, 30, 1);
        ChromeOptions opts = new ChromeOptions().setBinary(CHROMIUM.toString())
                .addArguments("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--window-size=1400,900");
        ChromeDriverService service = new ChromeDriverService.Builder().usingDriverExecutable(DRIVER.toFile()).usingAnyFreePort().build();
        try (LiveOperation op = new LiveOperation(TestScenarios.load("mapping"), new NativeBackend(), cc, 10);
             ConsoleServer server = new ConsoleServer(op, "127.0.0.1", 0, null)) {
            WebDriver browser = new ChromeDriver(service, opts);
            try {
                String base = "http://127.0.0.1:" + server.port();
                WebDriverWait wait = new WebDriverWait(browser, Duration.ofSeconds(20));
                browser.get(base + "/");
                wait.until(b -> b.findElements(By.cssSelector("circle[data-vehicle]")).size() == 3);
                // the scenario's own mission M1 comes at 6 s: end it, so that the drawn one is what the UAVs fly
                wait.until(b -> b.findElement(By.id("missionList")).getText().contains("M1"));
                endMission(browser, "M1");
                shot(browser, "console-fleet.png");
                WebElement map = browser.findElement(By.id("map"));
                // drag a rectangle in the map's upper left quarter
                int w = map.getSize().getWidth();
                int h = map.getSize().getHeight();
                new Actions(browser).moveToElement(map, -w / 4, -h / 4).clickAndHold().moveByOffset(w / 8, h / 8).release().perform();
                browser.findElement(By.id("add")).click();
                wait.until(b -> b.findElement(By.id("missionList")).getText().contains("M2"));
                assertThat(browser.findElement(By.id("errors")).getText()).isEmpty();
                // a replanning gives the new strips to the UAVs: the plan holds M2's tasks, drawn on the map
                wait.until(b -> plan(base).toString().contains("\"M2."));
                wait.until(b -> !b.findElements(By.cssSelector("#plan line")).isEmpty());
                wait.until(b -> !b.findElements(By.cssSelector("#timeline rect")).isEmpty());
                shot(browser, "console-planned.png");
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
                // a bad mission's errors come back beside the form
                browser.findElement(By.cssSelector("#fields input[data-name='rez']")).clear();
                browser.findElement(By.cssSelector("#fields input[data-name='rez']")).sendKeys("-1");
                new Actions(browser).moveToElement(map, 0, 0).clickAndHold().moveByOffset(40, 40).release().perform();
                browser.findElement(By.id("add")).click();
                wait.until(b -> b.findElement(By.id("errors")).getText().contains("$.rez"));
            } finally {
                browser.quit();
            }
        }
    }

    /** Clicks a mission's end button; the list is redrawn as events come, so a button gone stale is looked up again. */
    private static void endMission(WebDriver browser, String id) {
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
        try (var in = new java.net.URL(base + "/api/plan").openStream()) {
            return JSON.readTree(in);
        } catch (java.io.IOException e) {
            return JSON.nullNode();
        }
    }

    private static void shot(WebDriver b, String name) throws java.io.IOException {
        Path out = Path.of("target", name);
        Files.createDirectories(out.getParent());
        Files.write(out, ((TakesScreenshot) b).getScreenshotAs(OutputType.BYTES));
    }
}
