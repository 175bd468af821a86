using NUnit.Framework;

public class NUnitSins
{
    [Test]
    public void UsesMultiple()
    {
        Assert.Multiple(() => Assert.That(1, Is.EqualTo(1)));
    }
}
