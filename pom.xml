<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- The build: four modules in the data flow's order, over the one source tree at the top
       (src/main/java, src/test/java; each module compiles its packages of it, docs/architecture.md):
         uavta-core     the library: json, model, decompose, planning, record, control, sim, scenario,
                        operation, report data, testkit (Jackson, JTS, SLF4J, proj4j, JGraphT,
                        Commons Math only)
         uavta-console  the operator console (Javalin, Leaflet)
         uavta-bench    the benchmark; with -Ppeers the third-party solvers (jsprit, OR-Tools)
         uavta-cli      the command line and the run folder's charts (picocli, JFreeChart,
                        Logback); builds target/uavta.jar, the application
       mvn -B verify here builds and tests them all. -->
  <groupId>org.uavta</groupId>
  <artifactId>uav-task-allocation</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>pom</packaging>
  <name>uav-task-allocation</name>
  <description>Mission decomposition, task allocation and replanning for heterogeneous UAV teams</description>

  <modules>
    <module>modules/core</module>
    <module>modules/console</module>
    <module>modules/bench</module>
    <module>modules/cli</module>
  </modules>

  <properties>
    <maven.compiler.release>17</maven.compiler.release>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <jackson.version>2.21.4</jackson.version>
    <jts.version>1.20.0</jts.version>
    <slf4j.version>2.0.17</slf4j.version>
    <logback.version>1.5.38</logback.version>
    <picocli.version>4.7.7</picocli.version>
    <junit.version>5.14.2</junit.version>
    <assertj.version>3.27.7</assertj.version>
    <jqwik.version>1.9.3</jqwik.version>
    <surefire.version>3.5.4</surefire.version>
    <!-- the repository's root, where the sources, scenarios and target/uavta.jar are; each module sets it -->
    <uavta.root>${project.basedir}</uavta.root>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.junit</groupId>
        <artifactId>junit-bom</artifactId>
        <version>${junit.version}</version>
        <type>pom</type>
        <scope>import</scope>
      </dependency>
      <dependency><groupId>org.uavta</groupId><artifactId>uavta-core</artifactId><version>${project.version}</version></dependency>
      <dependency><groupId>org.uavta</groupId><artifactId>uavta-core</artifactId><version>${project.version}</version><type>test-jar</type></dependency>
      <dependency><groupId>org.uavta</groupId><artifactId>uavta-console</artifactId><version>${project.version}</version></dependency>
      <dependency><groupId>org.uavta</groupId><artifactId>uavta-bench</artifactId><version>${project.version}</version></dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.core</groupId>
        <artifactId>jackson-databind</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <groupId>org.locationtech.jts</groupId>
        <artifactId>jts-core</artifactId>
        <version>${jts.version}</version>
      </dependency>
      <dependency>
        <groupId>org.slf4j</groupId>
        <artifactId>slf4j-api</artifactId>
        <version>${slf4j.version}</version>
      </dependency>
      <dependency>
        <groupId>ch.qos.logback</groupId>
        <artifactId>logback-classic</artifactId>
        <version>${logback.version}</version>
      </dependency>
      <dependency>
        <groupId>org.locationtech.proj4j</groupId>
        <artifactId>proj4j</artifactId>
        <version>1.4.1</version>
      </dependency>
      <dependency>
        <groupId>org.jgrapht</groupId>
        <artifactId>jgrapht-core</artifactId>
        <version>1.5.2</version>
      </dependency>
      <dependency>
        <groupId>org.apache.commons</groupId>
        <artifactId>commons-math3</artifactId>
        <version>3.6.1</version>
      </dependency>
      <dependency>
        <groupId>org.jfree</groupId>
        <artifactId>jfreechart</artifactId>
        <version>1.5.6</version>
      </dependency>
      <dependency>
        <groupId>org.jfree</groupId>
        <artifactId>org.jfree.svg</artifactId>
        <version>5.0.6</version>
      </dependency>
      <dependency>
        <groupId>io.javalin</groupId>
        <artifactId>javalin</artifactId>
        <version>7.3.0</version>
      </dependency>
      <dependency>
        <groupId>org.webjars.npm</groupId>
        <artifactId>leaflet</artifactId>
        <version>1.9.4</version>
      </dependency>
      <dependency>
        <groupId>info.picocli</groupId>
        <artifactId>picocli</artifactId>
        <version>${picocli.version}</version>
      </dependency>
      <dependency>
        <groupId>org.locationtech.jts.io</groupId>
        <artifactId>jts-io-common</artifactId>
        <version>${jts.version}</version>
      </dependency>
      <dependency>
        <groupId>org.assertj</groupId>
        <artifactId>assertj-core</artifactId>
        <version>${assertj.version}</version>
      </dependency>
      <dependency>
        <groupId>net.jqwik</groupId>
        <artifactId>jqwik</artifactId>
        <version>${jqwik.version}</version>
      </dependency>
      <dependency>
        <groupId>org.seleniumhq.selenium</groupId>
        <artifactId>selenium-chrome-driver</artifactId>
        <version>4.53.0</version>
      </dependency>
      <dependency>
        <groupId>org.seleniumhq.selenium</groupId>
        <artifactId>selenium-support</artifactId>
        <version>4.53.0</version>
      </dependency>
      <dependency>
        <groupId>com.graphhopper</groupId>
        <artifactId>jsprit-core</artifactId>
        <version>1.8</version>
      </dependency>
      <dependency>
        <groupId>com.google.ortools</groupId>
        <artifactId>ortools-java</artifactId>
        <version>9.15.6755</version>
        <exclusions>
          <exclusion><groupId>com.google.ortools</groupId><artifactId>ortools-darwin-aarch64</artifactId></exclusion>
          <exclusion><groupId>com.google.ortools</groupId><artifactId>ortools-darwin-x86-64</artifactId></exclusion>
          <exclusion><groupId>com.google.ortools</groupId><artifactId>ortools-linux-aarch64</artifactId></exclusion>
          <exclusion><groupId>com.google.ortools</groupId><artifactId>ortools-win32-x86-64</artifactId></exclusion>
        </exclusions>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <!-- what every module's tests use -->
  <dependencies>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.assertj</groupId>
      <artifactId>assertj-core</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- the tests' logging binding (src/test/resources/logback-test.xml) -->
    <dependency>
      <groupId>ch.qos.logback</groupId>
      <artifactId>logback-classic</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <!-- every module compiles from the one source tree (its compiler includes say which packages) -->
    <sourceDirectory>${uavta.root}/src/main/java</sourceDirectory>
    <testSourceDirectory>${uavta.root}/src/test/java</testSourceDirectory>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.14.0</version>
          <configuration>
            <release>17</release>
            <compilerArgs>
              <arg>-Xlint:all,-serial,-processing</arg>
              <arg>-parameters</arg>
              <!-- the modules share one source tree: javac is given the module's own files and
                   finds nothing else on its source path (the module's folder holds no sources),
                   so a package using one of a later module fails to compile instead of being
                   compiled into this one -->
              <arg>-sourcepath</arg>
              <arg>${project.basedir}</arg>
            </compilerArgs>
          </configuration>
        </plugin>
        <!-- the tests run in the repository's root (scenarios/, config/, pddl/, src/test/python/
             and target/uavta.jar are paths from there) -->
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>${surefire.version}</version>
          <configuration>
            <includes>
              <include>**/*Test.java</include>
              <include>**/*Properties.java</include>
            </includes>
            <workingDirectory>${uavta.root}</workingDirectory>
            <trimStackTrace>false</trimStackTrace>
            <!-- jqwik keeps failed samples for a rerun: in the module's build folder, never the repository -->
            <systemPropertyVariables>
              <jqwik.database>${project.build.directory}/jqwik-database</jqwik.database>
            </systemPropertyVariables>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-failsafe-plugin</artifactId>
          <version>${surefire.version}</version>
          <configuration>
            <workingDirectory>${uavta.root}</workingDirectory>
          </configuration>
          <executions>
            <execution>
              <goals>
                <goal>integration-test</goal>
                <goal>verify</goal>
              </goals>
            </execution>
          </executions>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-shade-plugin</artifactId>
          <version>3.6.0</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-dependency-plugin</artifactId>
          <version>3.8.1</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>build-helper-maven-plugin</artifactId>
          <version>3.6.0</version>
        </plugin>
      </plugins>
    </pluginManagement>
    <plugins>
      <!-- each module compiles and tests its packages of the shared tree (docs/architecture.md) -->
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
      </plugin>
    </plugins>
  </build>
</project>
