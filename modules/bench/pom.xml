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

  <!-- The benchmark (uavta bench; org.uavta.bench). With the profile "peers" the third-party
       solvers and the exact models too (src/bench: jsprit, OR-Tools), found as services. -->
  <artifactId>uavta-bench</artifactId>
  <name>uavta-bench</name>

  <properties>
    <uavta.root>${project.basedir}/../..</uavta.root>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-core</artifactId>
    </dependency>
    <!-- bench console: the console under load -->
    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-console</artifactId>
    </dependency>

    <dependency>
      <groupId>org.uavta</groupId>
      <artifactId>uavta-core</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <profiles>
    <!-- third-party solvers for `uavta bench` only: mvn -Ppeers package -->
    <profile>
      <id>peers</id>
      <dependencies>
        <dependency>
          <groupId>com.graphhopper</groupId>
          <artifactId>jsprit-core</artifactId>
        </dependency>
        <dependency>
          <groupId>com.google.ortools</groupId>
          <artifactId>ortools-java</artifactId>
        </dependency>
      </dependencies>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>build-helper-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>peer-sources</id>
                <phase>generate-sources</phase>
                <goals><goal>add-source</goal></goals>
                <configuration><sources><source>${uavta.root}/src/bench/java</source></sources></configuration>
              </execution>
              <execution>
                <id>peer-tests</id>
                <phase>generate-test-sources</phase>
                <goals><goal>add-test-source</goal></goals>
                <configuration><sources><source>${uavta.root}/src/bench/test/java</source></sources></configuration>
              </execution>
              <execution>
                <id>peer-resources</id>
                <phase>generate-resources</phase>
                <goals><goal>add-resource</goal></goals>
                <configuration><resources><resource><directory>${uavta.root}/src/bench/resources</directory></resource></resources></configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>

  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <includes>
            <include>org/uavta/bench/**</include>
          </includes>
          <testIncludes>
            <include>org/uavta/bench/**</include>
          </testIncludes>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
