<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.uavta</groupId>
    <artifactId>uav-task-allocation</artifactId>
    <version>0.1.0-SNAPSHOT</version>
    <relativePath>../../pom.xml</relativePath>
  </parent>

  <!-- The operator console (uavta serve; org.uavta.serve and the page in src/main/resources/console) -->
  <artifactId>uavta-console</artifactId>
  <name>uavta-console</name>

  <properties>
    <uavta.root>${project.basedir}/../..</uavta.root>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-core</artifactId>
    </dependency>
    <!-- a small HTTP server with server-sent events -->
    <dependency>
      <groupId>io.javalin</groupId>
      <artifactId>javalin</artifactId>
    </dependency>
    <!-- the map: Leaflet (pan, zoom, scale, layers), served from the jar as a WebJar (no CDN) -->
    <dependency>
      <groupId>org.webjars.npm</groupId>
      <artifactId>leaflet</artifactId>
    </dependency>

    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-core</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <!-- the browser test drives a headless Chromium (Debian's chromium and chromium-driver, which .ci/run installs) -->
    <dependency>
      <groupId>org.seleniumhq.selenium</groupId>
      <artifactId>selenium-chrome-driver</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.seleniumhq.selenium</groupId>
      <artifactId>selenium-support</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>${uavta.root}/src/main/resources</directory>
        <includes>
          <include>console/**</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <includes>
            <include>org/uavta/serve/**</include>
          </includes>
          <testIncludes>
            <include>org/uavta/serve/**</include>
            <include>org/uavta/report/ConsolePaletteTest.java</include>
          </testIncludes>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
