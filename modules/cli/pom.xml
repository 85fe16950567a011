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

  <!-- The command line (uavta; org.uavta.cli) and the run folder with its charts
       (org.uavta.report.folder). Builds the application, target/uavta.jar at the repository's root,
       with every module and dependency in it. -->
  <artifactId>uavta-cli</artifactId>
  <name>uavta-cli</name>

  <properties>
    <uavta.root>${project.basedir}/../..</uavta.root>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-console</artifactId>
    </dependency>
    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-bench</artifactId>
    </dependency>
    <dependency>
      <groupId>info.picocli</groupId>
      <artifactId>picocli</artifactId>
    </dependency>
    <!-- the run folder's charts (report.folder.ReportWriter: map.svg, timeline.png) -->
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>org.jfree.svg</artifactId>
    </dependency>
    <!-- the library logs through slf4j-api only; Logback is the command line's binding -->
    <dependency>
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
      <scope>runtime</scope>
    </dependency>

    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-core</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.locationtech.jts.io</groupId>
      <artifactId>jts-io-common</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <resources>
      <resource>
        <directory>${uavta.root}/src/main/resources</directory>
        <includes>
          <include>uavta-logback.xml</include>
        </includes>
      </resource>
      <!-- the version the build gives, for uavta version -->
      <resource>
        <directory>${uavta.root}/src/main/filtered</directory>
        <filtering>true</filtering>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <includes>
            <include>org/uavta/cli/**</include>
            <include>org/uavta/report/folder/**</include>
          </includes>
          <testIncludes>
            <include>org/uavta/cli/**</include>
            <include>org/uavta/report/folder/**</include>
            <!-- tests of the library's packages that read the run folder or run the command line -->
            <include>org/uavta/report/KmlTest.java</include>
            <include>org/uavta/report/GeoJsonTest.java</include>
            <include>org/uavta/report/ChurnTest.java</include>
            <include>org/uavta/report/AutopilotMissionIT.java</include>
            <include>org/uavta/scenario/AirspaceScenarioIT.java</include>
            <include>org/uavta/scenario/KeptOutOfZonesIT.java</include>
            <include>org/uavta/scenario/AttritionScenarioIT.java</include>
            <include>org/uavta/sim/JsbsimIT.java</include>
          </testIncludes>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <outputFile>${uavta.root}/target/uavta.jar</outputFile>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.uavta.cli.Main</mainClass>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
              </transformers>
              <filters>
                <filter>
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/versions/*/module-info.class</exclude>
                    <exclude>module-info.class</exclude>
                  </excludes>
                </filter>
              </filters>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
