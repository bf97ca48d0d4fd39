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

  <!-- The library: traindyn.jar and the other JARs of README "Packaging". It knows nothing of the examples
       (LibraryJarIT checks the JARs with jdeps). -->
  <artifactId>traindyn</artifactId>
  <packaging>jar</packaging>
  <name>TrainDyn for Java</name>
  <description>Train movement dynamics for discrete-event railway simulation, and running-time calculation.</description>

  <dependencies>
    <dependency>
      <groupId>org.apache.commons</groupId>
      <artifactId>commons-math3</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.dataformat</groupId>
      <artifactId>jackson-dataformat-yaml</artifactId>
    </dependency>
    <dependency>
      <!-- railML (XML) infrastructure; brings Woodstox and the Stax2 API, relocated in the standalone JAR like the rest. -->
      <groupId>com.fasterxml.jackson.dataformat</groupId>
      <artifactId>jackson-dataformat-xml</artifactId>
    </dependency>

    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <build>
    <finalName>traindyn</finalName>
    <plugins>
      <plugin>
        <!-- Integration tests (*IT) run in verify, after package has built the JARs they check. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-failsafe-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <traindyn.standaloneJar>${project.build.directory}/traindyn-standalone.jar</traindyn.standaloneJar>
            <traindyn.jar>${project.build.directory}/traindyn.jar</traindyn.jar>
          </systemPropertyVariables>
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
        <configuration>
          <archive>
            <manifest>
              <mainClass>org.traindyn.cli.Main</mainClass>
              <addClasspath>true</addClasspath>
              <classpathPrefix>lib/</classpathPrefix>
            </manifest>
          </archive>
        </configuration>
        <executions>
          <!-- The shared test fixtures (org.traindyn.testing: trains, lines, named tolerances, the kept seeds) as
               traindyn-tests.jar, for the tests of examples/. Within the reactor, mvn test reads them from
               target/test-classes; nothing of it is published or installed. -->
          <execution>
            <id>test-fixtures</id>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- traindyn-sources.jar, for IDEs and debuggers. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-source-plugin</artifactId>
        <executions>
          <execution>
            <id>attach-sources</id>
            <goals><goal>jar-no-fork</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- traindyn-javadoc.jar (doclint settings in the parent). -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-javadoc-plugin</artifactId>
        <executions>
          <execution>
            <id>attach-javadocs</id>
            <goals><goal>jar</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- target/lib holds the runtime dependencies, so that java -jar target/traindyn.jar runs the command line. -->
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
        <!-- traindyn-standalone.jar: our classes with Commons Math, Jackson and SnakeYAML inside, relocated under
             org.traindyn.shaded so that it loads beside the versions that an AnyLogic model or an application
             already carries (DESIGN.md 4.4). Attached with a classifier; traindyn.jar stays the plain library. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-shade-plugin</artifactId>
        <executions>
          <execution>
            <id>standalone</id>
            <phase>package</phase>
            <goals><goal>shade</goal></goals>
            <configuration>
              <shadedArtifactAttached>true</shadedArtifactAttached>
              <shadedClassifierName>standalone</shadedClassifierName>
              <finalName>traindyn-standalone</finalName>
              <!-- The published POM keeps its dependencies: they are those of traindyn.jar. -->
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
                <!-- jackson-dataformat-xml's StAX parser (Woodstox) and the Stax2 API it is written against. -->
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
                  <artifact>*:*</artifact>
                  <excludes>
                    <!-- Signatures would not match the rewritten classes. -->
                    <exclude>META-INF/*.SF</exclude>
                    <exclude>META-INF/*.DSA</exclude>
                    <exclude>META-INF/*.RSA</exclude>
                    <exclude>META-INF/*.EC</exclude>
                    <!-- The dependencies' module descriptors name packages that no longer exist after relocation. -->
                    <exclude>module-info.class</exclude>
                    <!-- The shade plugin does not relocate multi-release entries: they would stay under their original
                         names (com/fasterxml/..., org/yaml/...). The base classes are complete; the versioned ones are
                         only faster number parsing (Jackson) and System.Logger (SnakeYAML). -->
                    <exclude>META-INF/versions/**</exclude>
                  </excludes>
                </filter>
                <!-- Licence and notice files are kept (Commons Math's under their own names). Every Jackson module carries
                     META-INF/LICENSE and META-INF/NOTICE: the same Apache License 2.0, and notices that jackson-core's
                     contain (it adds those of FastDoubleParser and Schubfach). Keep jackson-core's, not the first found. -->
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
                <!-- Woodstox: Apache License 2.0 as Jackson's. Its javax.xml.stream service files would make the
                     relocated parser every StAX user's default in the host's JVM; io.XmlFiles creates it by name. -->
                <filter>
                  <artifact>com.fasterxml.woodstox:woodstox-core</artifact>
                  <excludes>
                    <exclude>META-INF/LICENSE</exclude>
                    <exclude>META-INF/services/javax.xml.stream.*</exclude>
                  </excludes>
                </filter>
                <!-- The Stax2 API's BSD licence is kept as META-INF/stax2-api-LICENSE (IncludeResourceTransformer below). -->
                <filter>
                  <artifact>org.codehaus.woodstox:stax2-api</artifact>
                  <excludes><exclude>META-INF/LICENSE</exclude></excludes>
                </filter>
              </filters>
              <transformers>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ServicesResourceTransformer"/>
                <transformer implementation="org.apache.maven.plugins.shade.resource.IncludeResourceTransformer">
                  <resource>META-INF/stax2-api-LICENSE</resource>
                  <file>src/shade/stax2-api-LICENSE</file>
                </transformer>
                <transformer implementation="org.apache.maven.plugins.shade.resource.ManifestResourceTransformer">
                  <mainClass>org.traindyn.cli.Main</mainClass>
                  <manifestEntries>
                    <!-- Empty: drops traindyn.jar's Class-Path (lib/...), which would load the unrelocated libraries
                         wherever a lib/ lies beside this JAR (as in target/). -->
                    <Class-Path></Class-Path>
                  </manifestEntries>
                </transformer>
              </transformers>
            </configuration>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>

</project>
