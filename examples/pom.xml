<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <parent>
    <groupId>org.traindyn</groupId>
    <artifactId>traindyn-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>

  <!-- The paper's case study, written as a user would with the library's public API, and the entry point of
       ./traindyn: org.traindyn.examples.Main runs the example and hands every other command to the library's. -->
  <artifactId>traindyn-examples</artifactId>
  <packaging>jar</packaging>
  <name>TrainDyn for Java: examples</name>
  <description>The case study of the paper "Train movement dynamics within AnyLogic tool", run by ./traindyn.</description>

  <dependencies>
    <dependency>
      <groupId>org.traindyn</groupId>
      <artifactId>traindyn</artifactId>
    </dependency>
    <!-- Used directly (the scenario file, SVG and JSON output), besides through the library. -->
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
    <!-- The tests validate the network and timetable files against their JSON Schemas (the library itself does
         not depend on a validator: its readers check more than a schema can). -->
    <dependency>
      <groupId>com.networknt</groupId>
      <artifactId>json-schema-validator</artifactId>
      <version>2.0.8</version>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <finalName>traindyn-examples</finalName>
    <resources>
      <!-- The train files go in as classpath resources, so that the example runs from any directory on a fresh
           clone; the scenario defaults are built in (data/scenario.json holds the same values). -->
      <resource>
        <directory>data</directory>
        <targetPath>org/traindyn/examples/casestudy</targetPath>
        <includes>
          <include>trains/*.json</include>
        </includes>
      </resource>
    </resources>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.traindyn.examples.Main</mainClass>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <!-- target/lib holds the library and its dependencies: ./traindyn runs target/traindyn-examples.jar. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <id>copy-runtime-dependencies</id>
            <phase>package</phase>
            <goals><goal>copy-dependencies</goal></goals>
            <configuration>
              <includeScope>runtime</includeScope>
              <outputDirectory>${project.build.directory}/lib</outputDirectory>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- No JAR of its own is published, but its javadoc is still checked (doclint) in package. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <executions>
          <execution>
            <id>check-javadoc</id>
            <goals><goal>jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
  <profiles>
    <profile>
      <!-- The core's shared test fixtures (org.traindyn.testing: named tolerances, trains, lines), for the tests.
           Not with -Dmaven.test.skip=true (./traindyn builds so): the core then packs no test classes, and the
           examples compile none. -->
      <id>core-test-fixtures</id>
      <activation>
        <property>
          <name>maven.test.skip</name>
          <value>!true</value>
        </property>
      </activation>
      <dependencies>
        <dependency>
          <groupId>org.traindyn</groupId>
          <artifactId>traindyn</artifactId>
          <type>test-jar</type>
          <scope>test</scope>
        </dependency>
      </dependencies>
    </profile>
  </profiles>
</project>
