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

  <!-- JMH benchmarks of the library and of the case study, in src/jmh/java. A module of the build only with -Pjmh
       (root POM): mvn -Pjmh test-compile exec:exec -Djmh.args="..." (see README "Benchmarks"). They are test code
       (Java 17) and not run by the tests. -->
  <artifactId>traindyn-benchmarks</artifactId>
  <packaging>jar</packaging>
  <name>TrainDyn for Java: benchmarks</name>

  <properties>
    <jmh.args>.*</jmh.args>
    <!-- Nothing of this module is installed or published. -->
    <maven.install.skip>true</maven.install.skip>
    <maven.deploy.skip>true</maven.deploy.skip>
  </properties>

  <dependencies>
    <dependency>
      <groupId>org.traindyn</groupId>
      <artifactId>traindyn</artifactId>
    </dependency>
    <dependency>
      <groupId>org.traindyn</groupId>
      <artifactId>traindyn-examples</artifactId>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-core</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.openjdk.jmh</groupId>
      <artifactId>jmh-generator-annprocess</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <testSourceDirectory>src/jmh/java</testSourceDirectory>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-compiler-plugin</artifactId>
        <configuration>
          <annotationProcessorPaths>
            <path>
              <groupId>org.openjdk.jmh</groupId>
              <artifactId>jmh-generator-annprocess</artifactId>
              <version>${jmh.version}</version>
            </path>
          </annotationProcessorPaths>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.codehaus.mojo</groupId>
        <artifactId>exec-maven-plugin</artifactId>
        <configuration>
          <skip>false</skip>
          <executable>java</executable>
          <classpathScope>test</classpathScope>
          <!-- From the repository root, as the tests: RunningTimeBenchmark reads ../shared/reference. -->
          <workingDirectory>${traindyn.root}</workingDirectory>
          <!-- commandlineArgs is split on spaces, so -Djmh.args="-f 1 -wi 3 ..." reaches JMH as
               separate options; an <argument> would pass it as one string that JMH cannot parse. -->
          <commandlineArgs>-cp %classpath org.openjdk.jmh.Main ${jmh.args}</commandlineArgs>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
