// Asks lcm-spy's own type discovery (lcm.spy.LCMTypeDatabase, which scans the class path for
// classes with an LCM_FINGERPRINT) for each class named on the command line. Prints one line per
// name: "FOUND <name> <fingerprint>" when the database maps the class's fingerprint back to it,
// else "MISSING <name>". Run in source-file mode: java -cp lcm.jar:types.jar LcmTypeDiscovery.java
import lcm.spy.LCMTypeDatabase;

public class LcmTypeDiscovery {
  public static void main(String[] names) {
    LCMTypeDatabase database = new LCMTypeDatabase();
    for (String name : names) {
      try {
        Class<?> type = Class.forName(name);
        long fingerprint = type.getField("LCM_FINGERPRINT").getLong(null);
        if (database.getClassByFingerprint(fingerprint) == type) {
          System.out.println("FOUND " + name + " " + fingerprint);
          continue;
        }
      } catch (ReflectiveOperationException e) {
        // reported as missing below
      }
      System.out.println("MISSING " + name);
    }
  }
}
