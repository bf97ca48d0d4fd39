<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>

  <!-- The parent and aggregator: core/ is the library (org.traindyn:traindyn, the JARs of README "Packaging"),
       examples/ the case study that ./traindyn runs, on top of the library; benchmarks/ (JMH) joins with -Pjmh.
       Versions and the settings common to all modules are here; each module's own build is in its POM. -->
  <groupId>org.traindyn</groupId>
  <artifactId>traindyn-parent</artifactId>
  <version>0.1.0-SNAPSHOT</version>
  <packaging>pom</packaging>
  <name>TrainDyn for Java (parent)</name>
  <description>Train movement dynamics for discrete-event railway simulation, and running-time calculation.</description>

  <modules>
    <module>core</module>
    <module>examples</module>
    <module>spark</module>
  </modules>

  <properties>
    <project.build.sourceEncoding>UTF-8</project.build.sourceEncoding>
    <project.reporting.outputEncoding>UTF-8</project.reporting.outputEncoding>
    <!-- Main code runs inside AnyLogic 8.7/8.8 (Java 11); tests may use 17. -->
    <maven.compiler.release>11</maven.compiler.release>
    <maven.compiler.testRelease>17</maven.compiler.testRelease>
    <commons-math.version>3.6.1</commons-math.version>
    <jackson.version>2.22.3</jackson.version>
    <junit.version>5.14.1</junit.version>
    <jmh.version>1.37</jmh.version>
    <!-- Every module sits directly under the repository root. Tests and benchmarks run there, as they did before
         the split: they read README.md, examples/data and ../shared/reference relative to it. -->
    <traindyn.root>${project.parent.basedir}</traindyn.root>
  </properties>

  <dependencyManagement>
    <dependencies>
      <dependency>
        <groupId>org.traindyn</groupId>
        <artifactId>traindyn</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.traindyn</groupId>
        <artifactId>traindyn</artifactId>
        <version>${project.version}</version>
        <type>test-jar</type>
      </dependency>
      <dependency>
        <groupId>org.traindyn</groupId>
        <artifactId>traindyn-examples</artifactId>
        <version>${project.version}</version>
      </dependency>
      <dependency>
        <groupId>org.apache.commons</groupId>
        <artifactId>commons-math3</artifactId>
        <version>${commons-math.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.core</groupId>
        <artifactId>jackson-databind</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.dataformat</groupId>
        <artifactId>jackson-dataformat-yaml</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.dataformat</groupId>
        <artifactId>jackson-dataformat-xml</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <groupId>org.junit.jupiter</groupId>
        <artifactId>junit-jupiter</artifactId>
        <version>${junit.version}</version>
        <scope>test</scope>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-core</artifactId>
        <version>${jmh.version}</version>
      </dependency>
      <dependency>
        <groupId>org.openjdk.jmh</groupId>
        <artifactId>jmh-generator-annprocess</artifactId>
        <version>${jmh.version}</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <build>
    <pluginManagement>
      <plugins>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-compiler-plugin</artifactId>
          <version>3.13.0</version>
          <configuration>
            <compilerArgs>
              <arg>-Xlint:all,-serial,-processing</arg>
            </compilerArgs>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-surefire-plugin</artifactId>
          <version>3.5.4</version>
          <configuration>
            <trimStackTrace>true</trimStackTrace>
            <workingDirectory>${traindyn.root}</workingDirectory>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-failsafe-plugin</artifactId>
          <version>3.5.4</version>
          <configuration>
            <trimStackTrace>true</trimStackTrace>
            <workingDirectory>${traindyn.root}</workingDirectory>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-jar-plugin</artifactId>
          <version>3.4.2</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-source-plugin</artifactId>
          <version>3.3.1</version>
        </plugin>
        <plugin>
          <!-- Missing comments are not errors (doclint all but "missing"); broken links and bad HTML are. -->
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-javadoc-plugin</artifactId>
          <version>3.11.2</version>
          <configuration>
            <release>${maven.compiler.release}</release>
            <doclint>all,-missing</doclint>
            <quiet>true</quiet>
            <!-- No links to the JDK's online API: the build must not depend on a web site being reachable. -->
            <detectJavaApiLink>false</detectJavaApiLink>
          </configuration>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-dependency-plugin</artifactId>
          <version>3.8.1</version>
        </plugin>
        <plugin>
          <groupId>org.apache.maven.plugins</groupId>
          <artifactId>maven-shade-plugin</artifactId>
          <version>3.6.2</version>
        </plugin>
        <plugin>
          <groupId>org.codehaus.mojo</groupId>
          <artifactId>exec-maven-plugin</artifactId>
          <version>3.5.0</version>
        </plugin>
      </plugins>
    </pluginManagement>
  </build>

  <profiles>
    <!-- JMH benchmarks live in benchmarks/src/jmh/java; run them with
         mvn -Pjmh test-compile exec:exec -Djmh.args="..." (see README). -->
    <profile>
      <id>jmh</id>
      <modules>
        <module>benchmarks</module>
      </modules>
      <build>
        <plugins>
          <plugin>
            <!-- exec:exec runs in every module of the build: only benchmarks/ starts JMH (its POM sets skip to false).
                 The executable is a required parameter even where the goal is skipped. -->
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <configuration>
              <skip>true</skip>
              <executable>java</executable>
            </configuration>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
