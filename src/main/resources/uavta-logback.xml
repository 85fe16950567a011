<configuration>
  <appender name="STDERR" class="ch.qos.logback.core.ConsoleAppender">
    <target>System.err</target>
    <encoder>
      <pattern>%d{HH:mm:ss.SSS} %-5level %logger{20} - %msg%n</pattern>
    </encoder>
  </appender>
  <logger name="org.uavta" level="${UAVTA_LOG_LEVEL:-WARN}"/>
  <root level="WARN">
    <appender-ref ref="STDERR"/>
  </root>
</configuration>
