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

  <!-- The library a program embeds: the model, the decomposition, the planners, the controller,
       the simulators, the scenarios, the operation, the run's record and reports as data, and the
       test kit. It needs Jackson, JTS, SLF4J, proj4j, JGraphT and Commons Math only; CoreJarIT
       proves that its jar and its dependency tree hold nothing of the command line, the console or
       the bench. -->
  <artifactId>uavta-core</artifactId>
  <name>uavta-core</name>

  <properties>
    <uavta.root>${project.basedir}/../..</uavta.root>
  </properties>

  <dependencies>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>org.locationtech.jts</groupId>
      <artifactId>jts-core</artifactId>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-api</artifactId>
    </dependency>
    <!-- WGS84 longitude/latitude for a scenario's local metres: a maintained projection library
         instead of hand-written geodesy -->
    <dependency>
      <groupId>org.locationtech.proj4j</groupId>
      <artifactId>proj4j</artifactId>
    </dependency>
    <!-- shortest paths on the visibility graph around no-fly zones: a maintained graph library
         instead of another hand-written Dijkstra -->
    <dependency>
      <groupId>org.jgrapht</groupId>
      <artifactId>jgrapht-core</artifactId>
    </dependency>
    <!-- the lower bound of the thesis' metric (LowerBound): a small linear program, solved by its
         simplex solver rather than one of ours -->
    <dependency>
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-math3</artifactId>
    </dependency>

    <!-- a real GeoJSON reader for the tests of the GeoJSON written -->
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
          <include>org/uavta/sim/**</include>
        </includes>
      </resource>
      <resource>
        <directory>${uavta.root}/config</directory>
        <targetPath>config</targetPath>
      </resource>
      <resource>
        <directory>${uavta.root}/pddl</directory>
        <targetPath>pddl</targetPath>
        <includes>
          <include>domain.pddl</include>
          <include>solve.sh</include>
        </includes>
      </resource>
    </resources>
    <testResources>
      <testResource>
        <directory>${uavta.root}/src/test/resources</directory>
      </testResource>
    </testResources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <includes>
            <include>org/uavta/json/**</include>
            <include>org/uavta/model/**</include>
            <include>org/uavta/decompose/**</include>
            <include>org/uavta/planning/**</include>
            <include>org/uavta/record/**</include>
            <include>org/uavta/control/**</include>
            <include>org/uavta/sim/**</include>
            <include>org/uavta/scenario/**</include>
            <include>org/uavta/operation/**</include>
            <include>org/uavta/report/*.java</include>
            <include>org/uavta/testkit/**</include>
          </includes>
          <testIncludes>
            <include>org/uavta/*.java</include>
            <include>org/uavta/model/**</include>
            <include>org/uavta/decompose/**</include>
            <include>org/uavta/planning/**</include>
            <include>org/uavta/control/**</include>
            <include>org/uavta/sim/**</include>
            <include>org/uavta/scenario/**</include>
            <include>org/uavta/operation/**</include>
            <include>org/uavta/report/*.java</include>
            <include>org/uavta/testkit/**</include>
            <include>org/uavta/examples/**</include>
            <include>org/uavta/packaging/**</include>
          </testIncludes>
          <!-- tests of these packages that need the run folder, the command line or the console:
               they are in the modules that have them (uavta-cli, uavta-console) -->
          <testExcludes>
            <exclude>org/uavta/report/KmlTest.java</exclude>
            <exclude>org/uavta/report/GeoJsonTest.java</exclude>
            <exclude>org/uavta/report/ChurnTest.java</exclude>
            <exclude>org/uavta/report/AutopilotMissionIT.java</exclude>
            <exclude>org/uavta/report/ConsolePaletteTest.java</exclude>
            <exclude>org/uavta/scenario/AirspaceScenarioIT.java</exclude>
            <exclude>org/uavta/scenario/KeptOutOfZonesIT.java</exclude>
            <exclude>org/uavta/scenario/AttritionScenarioIT.java</exclude>
            <exclude>org/uavta/sim/JsbsimIT.java</exclude>
          </testExcludes>
        </configuration>
      </plugin>
      <!-- the tests' helpers (TestScenarios, TestPython, the fixtures) for the other modules' tests -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
      <!-- CoreJarIT reads what a project depending on the library gets: the runtime class path -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <id>library-class-path</id>
            <phase>package</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputProperty>uavta.core.classpath</outputProperty>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <uavta.core.jar>${project.build.directory}/${project.build.finalName}.jar</uavta.core.jar>
            <uavta.core.classpath>${uavta.core.classpath}</uavta.core.classpath>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
