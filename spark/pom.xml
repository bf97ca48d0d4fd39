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

  <!-- Replications and running-time batches on Apache Spark: target/traindyn-spark.jar, for spark-submit as it is,
       and for ./traindyn-spark, which runs it on a local master with Spark's JARs from this build
       (target/spark-classpath.txt). Spark is provided: a cluster brings its own. The library knows nothing of it. -->
  <artifactId>traindyn-spark</artifactId>
  <packaging>jar</packaging>
  <name>TrainDyn for Java: Spark jobs</name>
  <description>traindyn simulate's replications and batches of running times as Apache Spark jobs.</description>

  <properties>
    <spark.version>3.5.10</spark.version>
    <scala.binary.version>2.12</scala.binary.version>
    <!-- Main code at release 11, as the library's: Spark 3.5 runs on Java 8, 11 and 17, and the library needs 11,
         so the JAR runs on every Spark 3.5 cluster on Java 11 or newer. -->
    <!-- The JVM options Spark's own launcher adds on Java 17 (org.apache.spark.launcher.JavaModuleOptions in
         spark-launcher 3.5.10); ./traindyn-spark passes the same. -->
    <spark.java.options>-XX:+IgnoreUnrecognizedVMOptions --add-opens=java.base/java.lang=ALL-UNNAMED --add-opens=java.base/java.lang.invoke=ALL-UNNAMED --add-opens=java.base/java.lang.reflect=ALL-UNNAMED --add-opens=java.base/java.io=ALL-UNNAMED --add-opens=java.base/java.net=ALL-UNNAMED --add-opens=java.base/java.nio=ALL-UNNAMED --add-opens=java.base/java.util=ALL-UNNAMED --add-opens=java.base/java.util.concurrent=ALL-UNNAMED --add-opens=java.base/java.util.concurrent.atomic=ALL-UNNAMED --add-opens=java.base/jdk.internal.ref=ALL-UNNAMED --add-opens=java.base/sun.nio.ch=ALL-UNNAMED --add-opens=java.base/sun.nio.cs=ALL-UNNAMED --add-opens=java.base/sun.security.action=ALL-UNNAMED --add-opens=java.base/sun.util.calendar=ALL-UNNAMED --add-opens=java.security.jgss/sun.security.krb5=ALL-UNNAMED -Djdk.reflect.useDirectMethodHandle=false</spark.java.options>
  </properties>

  <dependencyManagement>
    <dependencies>
      <!-- One Jackson in this module's class path: the library's (2.22), which it needs (its parser limits are
           2.16+). Spark 3.5 brings 2.15 and a Scala module that runs only beside its own databind minor version,
           so the Scala module and the one other Jackson module Spark pulls in (through Arrow) follow to 2.22 here.
           Under spark-submit Spark keeps its own Jackson: the JAR carries the library's relocated (see shade). -->
      <dependency>
        <groupId>com.fasterxml.jackson.module</groupId>
        <artifactId>jackson-module-scala_${scala.binary.version}</artifactId>
        <version>2.22.1</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.datatype</groupId>
        <artifactId>jackson-datatype-jsr310</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <groupId>com.fasterxml.jackson.core</groupId>
        <artifactId>jackson-core</artifactId>
        <version>${jackson.version}</version>
      </dependency>
      <dependency>
        <!-- From 2.20 on, jackson-annotations has versions of two numbers. -->
        <groupId>com.fasterxml.jackson.core</groupId>
        <artifactId>jackson-annotations</artifactId>
        <version>2.22</version>
      </dependency>
    </dependencies>
  </dependencyManagement>

  <dependencies>
    <dependency>
      <groupId>org.traindyn</groupId>
      <artifactId>traindyn</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>org.apache.spark</groupId>
      <artifactId>spark-sql_${scala.binary.version}</artifactId>
      <version>${spark.version}</version>
      <scope>provided</scope>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <!-- The plain JAR of this module's classes; traindyn-spark.jar is the shaded one (below), made beside it, not
         over it: a shade over its own output would take in the previous build's shaded classes. -->
    <finalName>traindyn-spark-classes</finalName>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <argLine>${spark.java.options} -Dlog4j2.configurationFile=${project.basedir}/src/test/resources/log4j2-test.properties</argLine>
          <environmentVariables>
            <!-- As ./traindyn-spark on a local master: the tests' driver stays on the loopback interface. -->
            <SPARK_LOCAL_IP>127.0.0.1</SPARK_LOCAL_IP>
          </environmentVariables>
        </configuration>
      </plugin>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.traindyn.spark.Main</mainClass>
            </manifest>
          </archive>
        </configuration>
      </plugin>
      <plugin>
        <!-- target/spark-classpath.txt: Spark and its dependencies as resolved here, for ./traindyn-spark (a local
             master needs them; spark-submit has its own). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-dependency-plugin</artifactId>
        <executions>
          <execution>
            <id>spark-classpath</id>
            <phase>package</phase>
            <goals><goal>build-classpath</goal></goals>
            <configuration>
              <!-- Compile scope is compile and provided: Spark with the Jackson it runs on here. Not the library,
                   which is inside traindyn-spark.jar. -->
              <includeScope>compile</includeScope>
              <excludeGroupIds>org.traindyn</excludeGroupIds>
              <outputFile>${project.build.directory}/spark-classpath.txt</outputFile>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- traindyn-spark.jar holds this module's classes and the library with its dependencies, relocated under
             org.traindyn.shaded as in traindyn-standalone.jar: Spark's class path comes first on a cluster and has
             older Jackson (2.15), which the library cannot run on. Spark itself is not inside (provided). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <id>spark-jar</id>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <shadedArtifactAttached>true</shadedArtifactAttached>
              <shadedClassifierName>spark</shadedClassifierName>
              <finalName>traindyn-spark</finalName>
              <createDependencyReducedPom>false</createDependencyReducedPom>
              <relocations>
                <relocation>
                  <pattern>org.apache.commons.math3</pattern>
                  <shadedPattern>org.traindyn.shaded.org.apache.commons.math3</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>com.fasterxml.jackson</pattern>
                  <shadedPattern>org.traindyn.shaded.com.fasterxml.jackson</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>org.yaml.snakeyaml</pattern>
                  <shadedPattern>org.traindyn.shaded.org.yaml.snakeyaml</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>com.ctc.wstx</pattern>
                  <shadedPattern>org.traindyn.shaded.com.ctc.wstx</shadedPattern>
                </relocation>
                <relocation>
                  <pattern>org.codehaus.stax2</pattern>
                  <shadedPattern>org.traindyn.shaded.org.codehaus.stax2</shadedPattern>
                </relocation>
              </relocations>
              <filters>
                <filter>
                  <!-- As for traindyn-standalone.jar (core/pom.xml): signatures, module descriptors and the
                       multi-release entries the plugin would not relocate stay out. -->
                  <artifact>*:*</artifact>
                  <excludes>
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/*.EC</exclude>
                    <exclude>module-info.class</exclude>
                    <exclude>META-INF/versions/**</exclude>
                  </excludes>
                </filter>
                <filter>
                  <artifact>com.fasterxml.jackson.core:jackson-annotations</artifact>
                  <excludes><exclude>META-INF/LICENSE</exclude><exclude>META-INF/NOTICE</exclude></excludes>
                </filter>
                <filter>
                  <artifact>com.fasterxml.jackson.core:jackson-databind</artifact>
                  <excludes><exclude>META-INF/LICENSE</exclude><exclude>META-INF/NOTICE</exclude></excludes>
                </filter>
                <filter>
                  <artifact>com.fasterxml.jackson.dataformat:jackson-dataformat-yaml</artifact>
                  <excludes><exclude>META-INF/LICENSE</exclude><exclude>META-INF/NOTICE</exclude></excludes>
                </filter>
                <filter>
                  <artifact>com.fasterxml.jackson.dataformat:jackson-dataformat-xml</artifact>
                  <excludes><exclude>META-INF/LICENSE</exclude><exclude>META-INF/NOTICE</exclude></excludes>
                </filter>
                <filter>
                  <artifact>com.fasterxml.woodstox:woodstox-core</artifact>
                  <excludes>
                    <exclude>META-INF/LICENSE</exclude>
                    <exclude>META-INF/services/javax.xml.stream.*</exclude>
                  </excludes>
                </filter>
                <filter>
                  <artifact>org.codehaus.woodstox:stax2-api</artifact>
                  <excludes><exclude>META-INF/LICENSE</exclude></excludes>
                </filter>
              </filters>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.IncludeResourceTransformer">
                  <resource>META-INF/stax2-api-LICENSE</resource>
                  <file>${project.parent.basedir}/core/src/shade/stax2-api-LICENSE</file>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.traindyn.spark.Main</mainClass>
                </transformer>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- No javadoc JAR is published, but its javadoc is still checked (doclint) in package. -->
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
</project>
